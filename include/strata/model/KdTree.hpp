#pragma once
/// @file KdTree.hpp
/// @brief A static 2-D k-d tree over scattered points for k-nearest and radius searches.

#include <cstdint>
#include <limits>
#include <vector>

namespace strata::model {

/// A point in the plane, in metres relative to a local origin (the grid origin), so that
/// coordinates near 1e7 m keep their centimetres.
struct Point2 {
    double x = 0.0; ///< x relative to the origin, metres (SRS units)
    double y = 0.0; ///< y relative to the origin, metres (SRS units)
};

/// One neighbour found by a search.
struct Neighbour {
    std::uint32_t index = 0; ///< index of the point in the tree's input order
    double dist2 = 0.0;      ///< squared distance to the query point, square metres
};

/// What to search for.
struct NeighbourQuery {
    std::uint32_t k = 12; ///< at most this many neighbours (>= 1)
    /// Only points closer than this, metres; infinity = no limit.
    double maxDistM = std::numeric_limits<double>::infinity();
    /// Index of a point to skip (leave-one-out), or kNoExclude.
    std::uint32_t exclude = std::numeric_limits<std::uint32_t>::max();
};

/// The neighbours of one query, nearest first, and the work it took.
struct NeighbourResult {
    std::vector<Neighbour> neighbours; ///< nearest first; ties broken by lower index
    std::uint32_t pointsVisited = 0;   ///< points whose distance was computed (cost measure)
};

/// A balanced, implicit k-d tree: each median point is a node, ranges of at most 8 points are
/// leaves scanned linearly; the split axis is the wider spread of each range.
/// Build O(n log n) time, about 40 bytes per point; a k-nearest query costs O(k + log n) distance
/// evaluations on average for well-spread points (worst case O(n)).
/// Not modifiable once built; queries are const and safe from several threads.
class KdTree {
  public:
    /// Value of NeighbourQuery::exclude that excludes nothing.
    static constexpr std::uint32_t kNoExclude = std::numeric_limits<std::uint32_t>::max();

    /// Build over `points` (copied); throws ValueError on a non-finite coordinate or more than
    /// 2^32 - 2 points.
    explicit KdTree(std::vector<Point2> points);

    /// Number of points.
    std::size_t size() const { return m_points.size(); }
    /// Point number `index` in input order.
    const Point2& point(std::uint32_t index) const { return m_points[index]; }
    /// The k nearest points to (x, y) closer than q.maxDistM, skipping q.exclude.
    NeighbourResult nearest(double x, double y, const NeighbourQuery& q) const;

  private:
    struct Search;
    void build(std::uint32_t begin, std::uint32_t end);
    void visit(Search& s, std::uint32_t begin, std::uint32_t end) const;

    std::vector<Point2> m_points;       // input order
    std::vector<Point2> m_tree;         // tree order, for locality of the search
    std::vector<std::uint32_t> m_order; // tree order: index of the point at each position
    std::vector<std::uint8_t> m_axis;   // split axis of the node at each median position
};

} // namespace strata::model
