#pragma once
/// @file ScatterInterpolator.hpp
/// @brief Interpolation of scattered 2-D data (thickness or elevation at boreholes): nearest
/// neighbour, inverse distance weighting, ordinary kriging (all on one k-d tree) and linear
/// interpolation on a Delaunay triangulation.

#include "strata/model/KdTree.hpp"
#include "strata/model/Variogram.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace strata::model {

namespace detail {
class DelaunayTriangulation;
}

/// Interpolation method.
enum class InterpolatorKind {
    Nearest, ///< value of the nearest point: exact, discontinuous, O(log n) per query
    Idw,     ///< inverse distance weighting over the k nearest within the search radius
    Kriging, ///< ordinary kriging over the k nearest with a variogram fitted to the data
    /// Barycentric interpolation in the Delaunay triangle containing the query (gdal_grid's
    /// `-a linear`); outside the convex hull (and for fewer than 3 distinct or collinear
    /// points) the value of the nearest data point. Exact at data points, continuous inside
    /// the hull. Duplicate positions are collapsed: the lowest index gives the value there,
    /// as nearest does. Neighbours and search radius do not apply. Build O(n^2) (naive
    /// Bowyer-Watson), query O(1) on average.
    Linear,
    /// Universal kriging (kriging with a linear drift) over the driftNeighbours nearest: the
    /// weights sum to 1 and reproduce any plane exactly, so a regional slope (ground falling
    /// towards a river, a dipping horizon) is followed instead of pulled towards the local
    /// mean; the variogram is fitted to the residuals of the least-squares plane of all points.
    /// Where the neighbours are fewer than 3 or nearly collinear the drift cannot be estimated
    /// and it is ordinary kriging. Outside the points' bounding box the trend is not
    /// extrapolated: it is held at its value on the nearest point of the box (a slope fitted
    /// over a site says nothing about the ground a kilometre beyond it).
    UniversalKriging,
    /// Per variable, whichever kind has the lowest leave-one-out RMSE (ties to the one tried
    /// first: nearest, IDW, kriging, linear, then universal kriging; linear is tried only for at
    /// most kLinearAutoMaxPoints points); see chooseInterpolator and buildLayerCake.
    Auto,
};

/// Auto tries linear only for variables with at most this many points: its triangulation is
/// built in O(n^2) once per variable and kind tried (leave-one-out itself re-triangulates only
/// the held-out point's neighbours, O(1) per fold on average).
inline constexpr std::size_t kLinearAutoMaxPoints = 2000;

/// Lower-case name of a method: "nearest", "idw", "kriging", "linear", "universal-kriging",
/// "auto".
std::string_view interpolatorName(InterpolatorKind kind);
/// The method named "nearest", "idw", "kriging", "linear", "universal-kriging" or "auto"
/// (case-sensitive), or nothing.
std::optional<InterpolatorKind> parseInterpolatorKind(std::string_view name);

/// How to interpolate.
struct InterpolatorOptions {
    InterpolatorKind kind = InterpolatorKind::Idw; ///< method
    double idwPower = 2.0;                         ///< IDW distance exponent, > 0 (2 = Shepard)
    std::uint32_t neighbours = 12; ///< k nearest points used by IDW and kriging, >= 1
    /// k nearest points used by universal kriging, >= 1: it estimates the local slope from its
    /// neighbourhood as well, which a dozen points do poorly (on the real East India Dock
    /// collars its LOOCV RMSE is 0.120 m with 12, 0.107 m with all 24). Solving costs O(k^3).
    std::uint32_t driftNeighbours = 32;
    /// Only points closer than this are used by IDW and kriging, metres; 0 = no limit. Where
    /// none is that close the nearest point's value is used (never NaN, never a hole).
    double searchRadiusM = 0.0;
    VariogramModel variogram = VariogramModel::Auto; ///< kriging model family
};

/// Interpolates one variable given at scattered points. Built once (k-d tree, variogram fit),
/// then queried from any number of threads. Points are in metres relative to a local origin.
///
/// Exactness: nearest, IDW and linear return the data value at a data point (distance below
/// 1e-9 m);
/// kriging does too (gamma(0) = 0, the nugget acts just above 0). Callers that predict at cell
/// centres enforce exactness at data cells themselves.
///
/// Kriging robustness: the ordinary kriging system (k + 1 unknowns, covariance form) is solved
/// by Gaussian elimination with partial pivoting after adding a ridge of 1e-10 x sill to the
/// diagonal; if a pivot is still below 1e-12 of the largest entry (duplicate or nearly
/// coincident points with no nugget, a degenerate fit) the ridge is raised to 1e-6 then 1e-3 of
/// the sill, and if that fails or a weight is not finite the point falls back to IDW. Constant
/// data return the constant. The result is never NaN for finite input.
///
/// Accuracy (bench_interpolation, 400 points on a smooth surface of about 40 m relief over
/// 5 km, 12 neighbours): leave-one-out RMSE nearest 1.14 m, IDW 0.90 m, kriging 0.35 m
/// (gdal_grid's best, linear, 0.51 m). IDW and kriging run in double precision on coordinates
/// relative to the origin, so northings near 1e7 m cost nothing (gdal_grid's invdist, in
/// float32, is off by up to 2.6 cm there).
class ScatterInterpolator {
  public:
    /// Build from points and their values (same length, >= 1 point, all finite; throws
    /// ValueError otherwise). Kriging fits its variogram here: O(min(n, 2000)^2). Auto runs
    /// chooseInterpolator first and builds the kind it picks (options().kind says which).
    ScatterInterpolator(std::vector<Point2> points, std::vector<double> values,
                        const InterpolatorOptions& options);

    /// Value at (x, y), metres relative to the origin of the points. Cost: one k-d tree query
    /// plus O(k) (IDW) or O(k^3) (kriging).
    double predict(double x, double y) const { return predictExcluding(x, y, KdTree::kNoExclude); }
    /// Value at (x, y) as if point `exclude` were not in the data (leave-one-out); NaN if it was
    /// the only point. Linear answers from the triangulation without that point: where the
    /// query lies in a triangle touching it, the triangle comes from the Delaunay
    /// triangulation of its neighbours (the same as re-triangulating all the others there).
    double predictExcluding(double x, double y, std::uint32_t exclude) const;

    /// Number of data points.
    std::size_t size() const { return m_values.size(); }
    /// The data values in input order.
    const std::vector<double>& values() const { return m_values; }
    /// The fitted variogram (kriging only; universal kriging: of the residuals of the plane).
    const std::optional<Variogram>& variogram() const { return m_variogram; }
    /// The options used.
    const InterpolatorOptions& options() const { return m_options; }
    /// The k-d tree over the points.
    const KdTree& tree() const { return m_tree; }

  private:
    double idw(double x, double y, const std::vector<Neighbour>& near) const;
    double krige(double x, double y, const std::vector<Neighbour>& near, bool drift) const;
    double linear(double x, double y, std::uint32_t exclude, double nearestValue) const;

    KdTree m_tree;
    std::vector<double> m_values;
    InterpolatorOptions m_options;
    std::optional<Variogram> m_variogram;
    bool m_isConstant = false;
    // Linear only: the points, the triangulation of one point per position, and for each
    // position kept its next duplicate (kNoExclude if none), used when it is held out.
    std::vector<Point2> m_points;
    std::shared_ptr<const detail::DelaunayTriangulation> m_triangulation;
    std::vector<std::uint32_t> m_twin;
    // Universal kriging only: the points' bounding box, where the trend is held.
    Point2 m_boxMin{}, m_boxMax{};
};

/// Leave-one-out RMSE of one kind (not Auto) on the points themselves, metres (units of the
/// values); NaN for fewer than 2 points. Kriging fits its variogram once on all points.
double leaveOneOutRmse(const std::vector<Point2>& points, const std::vector<double>& values,
                       const InterpolatorOptions& options);

/// The kinds Auto tries for a variable of `points` points, in the order that breaks ties:
/// nearest, IDW, kriging, linear (only up to kLinearAutoMaxPoints points), universal kriging.
std::vector<InterpolatorKind> autoCandidates(std::size_t points);

/// The kind among autoCandidates(points.size()) with the lowest leave-one-out RMSE on the
/// points (options.kind is ignored). Ties, and sets too small to tell (< 2 points), go to the
/// kind tried first. The choice sees every point, so its LOOCV is slightly optimistic. Cost:
/// four or five LOOCV passes, O(n (log n + k^3)) plus two variogram fits and the O(n^2)
/// triangulation.
InterpolatorKind chooseInterpolator(const std::vector<Point2>& points,
                                    const std::vector<double>& values,
                                    const InterpolatorOptions& options);

} // namespace strata::model
