#include "io/borehole/BoreholeCollector.hpp"

#include "io/borehole/TextTable.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace strata::io::detail {

void BoreholeCollector::note(field::ReadNoteKind kind, const std::string& hole,
                             const std::string& source, const std::string& message) {
    if (m_strict && field::isRepair(kind))
        throw ParseError(source + ": " + message + " (--strict refuses repairs)");
    m_set.notes.push_back({kind, hole, source, message});
}

void BoreholeCollector::dropHole(const std::string& holeId, field::ReadNoteKind kind,
                                 const std::string& source, const std::string& why) {
    note(kind, holeId, source, "borehole '" + holeId + "' " + why + ": left out");
    m_dropped.insert(holeId);
}

void BoreholeCollector::addCollar(field::Borehole hole) {
    if (auto it = m_index.find(hole.id); it != m_index.end())
        throw ParseError(hole.source + ": borehole '" + hole.id + "' is already defined at " +
                         m_set.holes[it->second].source);
    m_index.emplace(hole.id, m_set.holes.size());
    m_set.holes.push_back(std::move(hole));
}

const field::Borehole& BoreholeCollector::collar(const std::string& id) const {
    return m_set.holes.at(m_index.at(id));
}

void BoreholeCollector::addInterval(const std::string& holeId, field::LogInterval interval) {
    if (!std::isfinite(interval.topDepthM) || !std::isfinite(interval.baseDepthM))
        throw ParseError(interval.source + ": borehole '" + holeId + "': depths " +
                         fmt(interval.topDepthM) + " and " + fmt(interval.baseDepthM) +
                         " m must be finite numbers");
    // Signs and order are checked per hole (checkDepths), where a log written with negative
    // depths can be told from one bad row.
    auto [it, isNew] = m_intervals.try_emplace(holeId);
    if (isNew)
        m_intervalOrder.push_back(holeId);
    it->second.push_back(std::move(interval));
}

void BoreholeCollector::nameUnit(const std::string& code, const std::string& name) {
    if (!code.empty() && !name.empty())
        m_names.try_emplace(code, name);
}

namespace {

std::string range(const field::LogInterval& v) {
    return fmt(v.topDepthM) + "-" + fmt(v.baseDepthM) + " m";
}

} // namespace

// Depths before the repairs below (documented in the README, "Repairs"): a log whose every
// depth is at or above the collar, some above it, was written with depths as negative
// numbers (elevations below the collar) and is negated; then an interval whose top is above
// the collar, or whose base is above its top, is left out; what lies within kDepthTolM of
// those bounds is clamped to them.
void BoreholeCollector::checkDepths(const std::string& holeId,
                                    std::vector<field::LogInterval>& log) {
    using field::ReadNoteKind;
    const std::string hole = "borehole '" + holeId + "': ";
    bool allUp = true, someUp = false;
    for (const auto& v : log) {
        allUp = allUp && v.topDepthM <= kDepthTolM && v.baseDepthM <= kDepthTolM;
        someUp = someUp || v.topDepthM < -kDepthTolM || v.baseDepthM < -kDepthTolM;
    }
    if (allUp && someUp) {
        note(ReadNoteKind::BadDepth, holeId, log.front().source,
             hole + "every depth is negative (" + fmt(log.front().topDepthM) + " to " +
                 fmt(log.front().baseDepthM) + " m first): read as depths below the collar");
        for (auto& v : log) v.topDepthM = -v.topDepthM, v.baseDepthM = -v.baseDepthM;
    }
    std::vector<field::LogInterval> kept;
    kept.reserve(log.size());
    for (auto& v : log) {
        if (v.topDepthM < -kDepthTolM) {
            note(ReadNoteKind::BadDepth, holeId, v.source,
                 hole + "top depth " + fmt(v.topDepthM) +
                     " m is above the collar (depths are measured downward from it): the "
                     "interval is left out");
            continue;
        }
        if (v.baseDepthM < v.topDepthM - kDepthTolM) {
            note(ReadNoteKind::BadDepth, holeId, v.source,
                 hole + "base depth " + fmt(v.baseDepthM) + " m is above the top depth " +
                     fmt(v.topDepthM) + " m: the interval is left out");
            continue;
        }
        v.topDepthM = std::max(v.topDepthM, 0.0);
        v.baseDepthM = std::max(v.baseDepthM, v.topDepthM);
        kept.push_back(std::move(v));
    }
    log = std::move(kept);
}

// The repair rules, in the order they apply to each interval against the one kept above it
// (documented in the README, "Repairs"):
// 1. a depth within the tolerance of the base above is that base (rounding noise, snapped);
// 2. an interval repeating the one above (same range and unit) is dropped;
// 3. an interval overlapping the one above starts at its base (the upper interval is kept,
//    as the first logged); if nothing is left of it, it is dropped;
// 4. a gap between two intervals stays a gap, which the model reads as unknown.
void BoreholeCollector::repairLog(const std::string& holeId, std::vector<field::LogInterval>& log) {
    using field::ReadNoteKind;
    std::stable_sort(log.begin(), log.end(), [](const auto& a, const auto& b) {
        if (a.topDepthM != b.topDepthM)
            return a.topDepthM < b.topDepthM;
        return a.baseDepthM < b.baseDepthM;
    });
    const double tol = m_toleranceM;
    const std::string hole = "borehole '" + holeId + "': ";
    std::vector<field::LogInterval> kept;
    kept.reserve(log.size());
    for (auto& here : log) {
        if (kept.empty()) {
            kept.push_back(std::move(here));
            continue;
        }
        const auto& above = kept.back();
        const double diff = here.topDepthM - above.baseDepthM;
        if (diff != 0.0 && std::fabs(diff) <= tol) {
            if (std::fabs(diff) > kDepthTolM)
                ++m_snapped;
            here.topDepthM = above.baseDepthM;
            if (here.baseDepthM < here.topDepthM)
                here.baseDepthM = here.topDepthM;
        }
        if (here.topDepthM < above.baseDepthM) {
            const bool same = here.unit == above.unit &&
                              std::fabs(here.topDepthM - above.topDepthM) <= tol &&
                              std::fabs(here.baseDepthM - above.baseDepthM) <= tol;
            if (same) {
                note(ReadNoteKind::Duplicate, holeId, here.source,
                     hole + "interval " + range(here) + " repeats the interval at " +
                         above.source + ": dropped");
                continue;
            }
            const std::string what = hole + "interval " + range(here) + " overlaps interval " +
                                     range(above) + " (" + above.source + ") by " +
                                     fmt(above.baseDepthM - here.topDepthM) + " m";
            if (here.baseDepthM <= above.baseDepthM + tol) {
                note(ReadNoteKind::Overlap, holeId, here.source,
                     what + ": dropped, it lies within the interval above");
                continue;
            }
            here.topDepthM = above.baseDepthM;
            note(ReadNoteKind::Overlap, holeId, here.source,
                 what + ": it now starts at " + fmt(here.topDepthM) + " m");
        } else if (here.topDepthM > above.baseDepthM) {
            note(ReadNoteKind::Gap, holeId, here.source,
                 hole + "gap of " + fmt(here.topDepthM - above.baseDepthM) + " m between " +
                     range(above) + " and " + range(here) + ": left as unknown");
        }
        kept.push_back(std::move(here));
    }
    log = std::move(kept);
}

field::BoreholeSet BoreholeCollector::finish(const std::vector<UnitLegend>& legends,
                                             const std::string& collarFile) {
    for (const auto& id : m_intervalOrder) {
        auto& log = m_intervals[id];
        auto at = m_index.find(id);
        if (m_dropped.contains(id))
            continue; // left out with a note when its collar was read
        if (at == m_index.end()) {
            note(field::ReadNoteKind::MissingPosition, id, log.front().source,
                 "borehole '" + id + "' has no collar in " + collarFile + ": its " +
                     std::to_string(log.size()) + " interval(s) are left out");
            continue;
        }
        checkDepths(id, log);
        repairLog(id, log);
        m_set.holes[at->second].intervals = std::move(log);
    }
    if (m_snapped > 0)
        m_set.notes.push_back({field::ReadNoteKind::DepthNoise, "", collarFile,
                               std::to_string(m_snapped) + " depth(s) within " + fmt(m_toleranceM) +
                                   " m of the base above snapped to it"});
    for (const auto& hole : m_set.holes) {
        for (const auto& v : hole.intervals) {
            if (v.unit.empty() || m_set.units.contains(v.unit))
                continue;
            Material m;
            m.code = v.unit;
            if (const Material* known = findUnit(legends, v.unit)) {
                m.name = known->name;
                m.colour = known->colour;
            } else if (auto n = m_names.find(v.unit); n != m_names.end()) {
                m.name = n->second;
            } else {
                m.name = v.unit;
            }
            m_set.units.emplace(v.unit, std::move(m));
        }
    }
    return std::move(m_set);
}

std::vector<UnitLegend> readLegends(const std::vector<std::filesystem::path>& paths) {
    std::vector<UnitLegend> legends;
    for (const auto& p : paths)
        legends.push_back(readUnitLegendCsv(p));
    return legends;
}

} // namespace strata::io::detail
