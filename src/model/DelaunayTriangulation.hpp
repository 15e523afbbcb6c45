#pragma once
// Private: a Delaunay triangulation of scattered points for InterpolatorKind::Linear.

#include "strata/model/KdTree.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace strata::model::detail {

/// Delaunay triangulation (Bowyer-Watson, naive cavity search: O(n^2) build, fine for the few
/// thousand points it is meant for) of a subset of points given in metres relative to a local
/// origin. The points are recentred and scaled to about [-1, 1] inside, orientation and
/// in-circle tests run in double with a small epsilon. Callers collapse duplicate points
/// first. Fewer than 3 points, or collinear ones, give no triangle (locate finds nothing).
/// Triangles lost at the hull to the bounding super-triangle (thin slivers along nearly
/// straight hull edges) are treated as outside. Const queries are safe from several threads.
class DelaunayTriangulation {
  public:
    /// The triangle containing a query and its barycentric weights (>= -1e-9, sum 1).
    struct Location {
        std::array<std::uint32_t, 3> vertex; ///< indices into the points
        std::array<double, 3> weight;
    };

    /// Triangulate points[ids[i]]; `withAdjacency` also records each vertex's neighbours.
    DelaunayTriangulation(const std::vector<Point2>& points, std::span<const std::uint32_t> ids,
                          bool withAdjacency);

    /// The triangle containing (x, y) (metres relative to the origin), or nothing outside.
    std::optional<Location> locate(double x, double y) const;
    /// Number of triangles.
    std::size_t size() const { return m_tris.size(); }
    /// The vertices joined to `id` by an edge (needs withAdjacency; empty for a non-vertex).
    std::span<const std::uint32_t> neighbours(std::uint32_t id) const;

  private:
    struct P {
        double x, y;
    };
    P norm(double x, double y) const { return {(x - m_cx) * m_inv, (y - m_cy) * m_inv}; }
    std::optional<Location> inTriangle(std::size_t t, P q) const;

    std::vector<std::uint32_t> m_ids;                 // local vertex -> original index
    std::vector<P> m_p;                               // normalised, by local vertex
    std::vector<std::array<std::uint32_t, 3>> m_tris; // local vertices, counter-clockwise
    double m_cx = 0.0, m_cy = 0.0, m_inv = 1.0;       // normalisation
    // Bucket grid over the normalised bounding box for point location.
    double m_gx0 = 0.0, m_gy0 = 0.0, m_gcell = 1.0;
    std::uint32_t m_gnx = 0, m_gny = 0;
    std::vector<std::uint32_t> m_bucketStart, m_bucketTris;
    std::vector<std::uint32_t> m_adjStart, m_adj; // CSR by original index
};

} // namespace strata::model::detail
