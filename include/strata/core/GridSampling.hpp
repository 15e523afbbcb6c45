#pragma once
/// @file GridSampling.hpp
/// @brief The one bilinear sampler over values on the cells of a Grid2D (DEM tops, draped
/// images, rasters), with one rule for cells without data.

#include "strata/core/Grid2D.hpp"

#include <span>

namespace strata {

/// The value at (x, y) (SRS units) of `values` (one per cell of `grid`, i fastest, NaN = no
/// data), bilinear between the four nearest cell centres, clamped to the outermost centres at
/// the edges (exact at centres). Centres without data are left out and the weights of the
/// others renormalised, so no-data neither spreads nor is invented: NaN outside the grid, in
/// a cell without data, or when no centre around the point has data. O(1).
double sampleBilinear(const Grid2D& grid, std::span<const double> values, double x, double y);

/// The value of the cell containing (x, y): NaN outside the grid or in a cell without data.
double sampleNearest(const Grid2D& grid, std::span<const double> values, double x, double y);

} // namespace strata
