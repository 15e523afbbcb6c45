#pragma once
/// @file TopSurface.hpp
/// @brief The top surface a layer-cake model hangs from, when it is not interpolated from the
/// collars: a DEM as a callable or as a plain grid of heights.

#include "strata/core/Grid2D.hpp"

#include <functional>
#include <vector>

namespace strata::model {

/// Ground height at a world point (x, y in the SRS units of the boreholes), metres above the
/// vertical datum; NaN where there is no value. Called from one thread only.
using SurfaceFunction = std::function<double(double xM, double yM)>;

/// A raster of heights on cell centres (e.g. a DEM read by io/raster).
struct SurfaceGrid {
    Grid2D grid;                  ///< georeferencing (same SRS as the boreholes)
    std::vector<double> heightsM; ///< grid.cellCount() heights, row-major (i fastest), NaN = none
};

/// A SurfaceFunction sampling `surface` with core's sampleBilinear (exact at centres, clamped
/// to the edge half-cells, centres without a value left out and the others renormalised; NaN
/// outside the grid or in a cell without a value). Throws ValueError if the grid is invalid or
/// the heights have the wrong size.
SurfaceFunction surfaceFromGrid(SurfaceGrid surface);

} // namespace strata::model
