#pragma once
/// @file GridRaster.hpp
/// @brief 2-D rasters the map-algebra operators produce and take: scalar maps (horizon top,
/// base, thickness; zone rasters) and categorical images (horizontal slices, vertical
/// sections).

#include "strata/core/Grid2D.hpp"
#include "strata/core/MaterialTable.hpp"

#include <string>
#include <vector>

namespace strata::field {

/// A scalar map on a horizontal grid; values in Grid2D cell order (row j = 0 south), NaN where
/// there is no value.
struct ScalarRaster {
    Grid2D grid;                ///< cells and SRS
    std::string name;           ///< what the values are, e.g. "klei top"
    std::string unit;           ///< UCUM unit, e.g. "m"; empty if none
    std::vector<double> values; ///< nx * ny values, NaN = no data
    /// Value of cell (i, j) (no bounds check).
    double at(std::uint32_t i, std::uint32_t j) const { return values[i + std::size_t(grid.nx) * j]; }
    friend bool operator==(const ScalarRaster&, const ScalarRaster&) = default;
};

/// A point of a polyline in map coordinates (SRS units).
struct MapPoint {
    double x = 0.0; ///< x, SRS units
    double y = 0.0; ///< y, SRS units
    friend bool operator==(const MapPoint&, const MapPoint&) = default;
};

/// Which plane a categorical raster lies in.
enum class RasterPlane {
    Horizontal, ///< a slice at one height: grid x, y are map coordinates
    Vertical,   ///< a section: grid x is the distance along `path` (m), grid y the height (m)
};

/// A categorical 2-D raster of material ids (unknown = 0), row j = 0 lowest (south, or the
/// bottom of a section).
struct MaterialRaster {
    RasterPlane plane = RasterPlane::Horizontal; ///< slice or section
    Grid2D grid;                  ///< cells; for a section x0 = 0, y0 = lowest height above datum
    MaterialTable materials;      ///< the materials the ids name
    std::vector<MaterialId> values; ///< nx * ny ids
    std::vector<MapPoint> path;   ///< a section's polyline vertices (empty for a slice)
    double height = 0.0;          ///< a slice's height, metres above datum (unused for sections)
    /// Id of cell (i, j) (no bounds check).
    MaterialId at(std::uint32_t i, std::uint32_t j) const { return values[i + std::size_t(grid.nx) * j]; }
    friend bool operator==(const MaterialRaster&, const MaterialRaster&) = default;
};

} // namespace strata::field
