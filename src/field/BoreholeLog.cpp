#include "strata/field/BoreholeLog.hpp"

namespace strata::field {

bool isRepair(ReadNoteKind kind) {
    switch (kind) {
    case ReadNoteKind::DepthNoise: // rounding noise, not a change of what was logged
    case ReadNoteKind::Desurveyed:
    case ReadNoteKind::Reprojected:
    case ReadNoteKind::MergedGroups:
    case ReadNoteKind::AssumedSrs:
    case ReadNoteKind::ColumnChoice:
        return false;
    default:
        return true;
    }
}

const char* readNoteKindName(ReadNoteKind kind) {
    switch (kind) {
    case ReadNoteKind::DepthNoise: return "depth-noise";
    case ReadNoteKind::Overlap: return "overlap";
    case ReadNoteKind::Duplicate: return "duplicate";
    case ReadNoteKind::Gap: return "gap";
    case ReadNoteKind::MissingDepth: return "missing-depth";
    case ReadNoteKind::BadDepth: return "bad-depth";
    case ReadNoteKind::MissingPosition: return "missing-position";
    case ReadNoteKind::MissingGroundLevel: return "missing-ground-level";
    case ReadNoteKind::BadOrientation: return "bad-orientation";
    case ReadNoteKind::Desurveyed: return "desurveyed";
    case ReadNoteKind::Reprojected: return "reprojected";
    case ReadNoteKind::MergedGroups: return "merged-groups";
    case ReadNoteKind::AssumedSrs: return "assumed-srs";
    case ReadNoteKind::ColumnChoice: return "column-choice";
    }
    return "note";
}

} // namespace strata::field
