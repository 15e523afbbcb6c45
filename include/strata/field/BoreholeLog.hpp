#pragma once
/// @file BoreholeLog.hpp
/// @brief Borehole logs as sampled geo-fields (S&IBGF, thesis 3.3): each hole is a vertical
/// sequence of units at one (x, y), the raw material of a layer-cake model.

#include "strata/core/MaterialTable.hpp"

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace strata::field {

/// One logged interval: depths below the collar along a vertical hole, metres, downward.
struct LogInterval {
    double topDepthM = 0.0;  ///< depth of the top below the collar, metres, >= 0
    double baseDepthM = 0.0; ///< depth of the base below the collar, metres, >= topDepthM
    std::string unit;        ///< code of the unit (AGS GEOL_GEOL or GEOL_LEG, CSV lithology); empty = unknown
    std::string source;      ///< where it was read, "file:line", for messages
    /// Horizontal position of the interval's middle (SRS units of the set) for a desurveyed
    /// inclined hole; NaN for a vertical hole (the interval lies below the hole's x, y).
    double midX = std::numeric_limits<double>::quiet_NaN();
    double midY = std::numeric_limits<double>::quiet_NaN(); ///< see midX
};

/// One borehole (or trial pit) as a vertical sequence of units. An inclined hole is
/// desurveyed by its reader: depths become true vertical depths below the collar and x, y
/// the point where the hole is at half its logged length.
struct Borehole {
    std::string id;                     ///< hole id, e.g. AGS LOCA_ID
    double x = 0.0;                     ///< collar x (easting), SRS units of the set
    double y = 0.0;                     ///< collar y (northing), SRS units of the set
    double collarZ = 0.0;               ///< collar (ground) elevation, metres above the vertical datum; NaN = not given
    std::vector<LogInterval> intervals; ///< sorted top to bottom
    std::string source;                 ///< where the collar was read, "file:line"
};

/// What a reader did to data that was not as the format expects, or what it assumed.
enum class ReadNoteKind {
    DepthNoise,        ///< depths within the tolerance snapped together (rounding noise)
    Overlap,           ///< an interval overlapping the one above was cut to start at its base (repair)
    Duplicate,         ///< a repeated interval (same range and unit) was dropped (repair)
    Gap,               ///< a gap between consecutive intervals was left as unknown (repair)
    MissingDepth,      ///< an interval without top or base was left out or closed (repair)
    BadDepth,          ///< depths written negative were negated, or an interval whose base is above
                       ///< its top (or top above the collar) was left out (repair)
    MissingPosition,   ///< a hole without coordinates was left out (repair)
    MissingGroundLevel,///< a hole without ground level was left out, or filled from a DEM (repair)
    BadOrientation,    ///< a filler or impossible inclination; the hole taken as vertical (repair)
    Desurveyed,        ///< a straight inclined hole was desurveyed (assumption)
    Reprojected,       ///< a file's collars were converted to the set's SRS (assumption)
    MergedGroups,      ///< a table split into several blocks was merged by its key (assumption)
    AssumedSrs,        ///< an SRS was assumed because the file gives none (assumption)
    ColumnChoice,      ///< which column of several candidates was taken (assumption)
};

/// A repair or assumption of a reader, for the user to see.
struct ReadNote {
    ReadNoteKind kind = ReadNoteKind::DepthNoise; ///< what was done
    std::string hole;                             ///< the hole it concerns, empty for the file
    std::string source;                           ///< "file:line" of the data concerned
    std::string message;                          ///< a complete sentence saying what was done
};

/// True for kinds that change or drop data (what strict reading refuses); false for
/// assumptions stated once.
bool isRepair(ReadNoteKind kind);

/// Short lower-case name of a note kind, e.g. "overlap" (for summaries and JSON).
const char* readNoteKindName(ReadNoteKind kind);

/// A set of boreholes in one SRS with the units they name.
struct BoreholeSet {
    std::string srs;                         ///< SRS identifier of x, y (e.g. "EPSG:27700"), may be empty
    std::vector<Borehole> holes;             ///< in the order read
    std::map<std::string, Material> units;   ///< unit code -> name, code, colour
    std::vector<ReadNote> notes;             ///< repairs and assumptions made while reading, in order
};

} // namespace strata::field
