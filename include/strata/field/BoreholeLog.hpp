#pragma once
/// @file BoreholeLog.hpp
/// @brief Borehole logs as sampled geo-fields (S&IBGF, thesis 3.3): each hole is a vertical
/// sequence of units at one (x, y), the raw material of a layer-cake model.

#include "strata/core/MaterialTable.hpp"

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
};

/// One vertical borehole (or trial pit).
struct Borehole {
    std::string id;                     ///< hole id, e.g. AGS LOCA_ID
    double x = 0.0;                     ///< collar x (easting), SRS units of the set
    double y = 0.0;                     ///< collar y (northing), SRS units of the set
    double collarZ = 0.0;               ///< collar (ground) elevation, metres above the vertical datum
    std::vector<LogInterval> intervals; ///< sorted top to bottom
    std::string source;                 ///< where the collar was read, "file:line"
};

/// A set of boreholes in one SRS with the units they name.
struct BoreholeSet {
    std::string srs;                         ///< SRS identifier of x, y (e.g. "EPSG:27700"), may be empty
    std::vector<Borehole> holes;             ///< in the order read
    std::map<std::string, Material> units;   ///< unit code -> name, code, colour
};

} // namespace strata::field
