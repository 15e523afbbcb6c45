#pragma once
// Scattered points on a known smooth surface at UTM-south-like coordinates (northing near
// 1e7 m), the grid they are interpolated on, and our interpolators run over them: shared by
// InterpolationBench.cpp and the gdal_grid comparison export.

#include "strata/core/Grid2D.hpp"
#include "strata/model/ScatterInterpolator.hpp"

#include <string>
#include <vector>

namespace strata::bench {

/// The synthetic case: points, their values and the grid, with the truth as a function.
struct ScatterCase {
    Grid2D grid;                    ///< 250 x 250 cells of 20 m
    std::vector<double> x, y, z;    ///< world coordinates (metres) and values (metres)
    std::vector<model::Point2> rel; ///< x, y relative to the grid origin
    /// The smooth truth at a point relative to the grid origin, metres (range about 40 m).
    static double truth(double xRel, double yRel);
};

/// `n` points, uniformly scattered and seeded, over the 5 km square of the grid.
const ScatterCase& scatterCase(std::size_t n = 400);

/// Error of a method against the truth or at held-out points, with its run time.
struct ErrorTime {
    double rmseM = 0.0;   ///< root mean square error, metres
    double maxM = 0.0;    ///< largest absolute error, metres
    double seconds = 0.0; ///< wall time, seconds
};

/// Values on every cell centre, row-major, and the wall time including the fit.
struct GridRun {
    std::vector<double> values; ///< metres
    double seconds = 0.0;       ///< wall time, seconds
};

/// Our interpolation on every cell centre (parallel over cells).
GridRun gridValues(const ScatterCase& c, model::InterpolatorKind kind);
/// Error of grid values against the truth at the cell centres.
ErrorTime gridError(const ScatterCase& c, const std::vector<double>& values);
/// Leave-one-out over all points in one process (one k-d tree, parallel folds).
ErrorTime leaveOneOut(const ScatterCase& c, model::InterpolatorKind kind);

/// Options used for every method (12 neighbours, power 2, auto variogram).
model::InterpolatorOptions benchOptions(model::InterpolatorKind kind);

/// The East India Dock logs folder, or empty if not present.
std::string realDataDir();

} // namespace strata::bench
