#pragma once
/// @file ZoneTable.hpp
/// @brief The table of a zonal operation: one row per zone.

#include <string>
#include <vector>

namespace strata::field {

/// One zone's aggregate.
struct ZoneRow {
    std::string zone;        ///< zone name (the zone material's name, or the raster value)
    std::string code;        ///< zone code (the zone material's source code), may be empty
    double percent = 0.0;    ///< share of the zone's known volume that has the material, 0-100
    double volumeM3 = 0.0;   ///< volume of the material inside the zone, m3
    double zoneVolumeM3 = 0.0; ///< volume of the zone, m3
    friend bool operator==(const ZoneRow&, const ZoneRow&) = default;
};

/// Result table of a zonal operation, rows in zone order.
struct ZoneTable {
    std::string material;     ///< the material whose share is measured
    std::vector<ZoneRow> rows; ///< one row per zone that has volume
    friend bool operator==(const ZoneTable&, const ZoneTable&) = default;
};

} // namespace strata::field
