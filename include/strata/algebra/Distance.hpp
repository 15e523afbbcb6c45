#pragma once
/// @file Distance.hpp
/// @brief Global map algebra (thesis 4.5, table 4.2 "Euclidean distance to a position"): the
/// distance from every interval's representative geo-atom (its cuboid's centre: cell centre,
/// mid height) to a world position, or to the nearest interval of a material, as a sampled
/// geo-field with one value per interval, or as a property column on the stacks.
///
/// Distances are Euclidean in world units, so x and y must be metres like z; a model whose SRS
/// is in degrees is refused (UnsupportedError). Cells may be anisotropic (dx != dy != dz).

#include "strata/core/StackGrid.hpp"
#include "strata/field/PointField.hpp"

#include <cstdint>
#include <vector>

namespace strata::algebra {

/// Options of the distance operators.
struct DistanceOptions {
    unsigned threads = 0; ///< threads, 0 = all cores
};

/// The representative geo-atom of every interval, in interval order: x, y the cell centre (SRS
/// units), z the middle of the interval, metres above datum.
std::vector<Point3> representativePoints(const StackGrid& model);

/// Distance (m) from every interval's representative geo-atom to `target` (x, y in the
/// model's SRS units, z metres above datum): a PointField named "distance", unit "m", one
/// value per interval in interval order. Throws ValueError for a non-finite target.
field::PointField distanceToPoint(const StackGrid& model, const Point3& target,
                                  const DistanceOptions& options = {});

/// Exact distance queries to the union of one material's cuboids (cell footprint x interval
/// height) in a model: a bounding-volume hierarchy over the columns that hold the material,
/// each column keeping its runs of the material sorted by height for a binary search in z.
/// Build O(n log n) in the material's columns; a query visits O(log n) nodes for a nearby
/// material (the worst case, all columns equidistant, is O(n)). Exact to double rounding of
/// the box faces; 0 inside or on a cuboid.
class MaterialDistanceIndex {
  public:
    /// Index the intervals of `material` in `model` (adjacent runs merged).
    MaterialDistanceIndex(const StackGrid& model, MaterialId material);
    /// True if the model has no interval of the material.
    bool isEmpty() const { return m_columns.empty(); }
    /// Number of cells holding the material.
    std::size_t columnCount() const { return m_columns.size(); }
    /// Distance (m) from a world point to the nearest cuboid of the material; +infinity for an
    /// empty index. Safe to call concurrently.
    double distance(const Point3& p) const;

  private:
    struct Column {
        double x0, x1, y0, y1; // footprint, SRS units
        std::uint64_t first;   // first run in m_lo/m_hi
        std::uint32_t count;   // runs
    };
    struct Node {
        double box[6];           // xmin, xmax, ymin, ymax, zmin, zmax
        std::uint32_t left = 0;  // first child (right = left + 1), or first column of a leaf
        std::uint32_t count = 0; // columns of a leaf, 0 for an inner node
    };
    void fill(std::uint32_t node, std::vector<std::uint32_t>& order, std::size_t b, std::size_t e);
    double columnDistance2(const Column& c, const Point3& p) const;

    std::vector<Column> m_columns;
    std::vector<double> m_lo, m_hi; // runs of the material, world heights, sorted per column
    std::vector<Node> m_nodes;
};

/// Distance (m) from every interval's representative geo-atom to the nearest point of any
/// cuboid of `material` (0 for the material's own intervals), as for distanceToPoint. Throws
/// ValueError if `material` is unknown, not in the table, or has no interval in the model (the
/// distance would be undefined: check for the material first to treat that case yourself).
field::PointField distanceToMaterial(const StackGrid& model, MaterialId material,
                                     const DistanceOptions& options = {});

/// The model with a field of one scalar per interval (as the distance operators return) as
/// a property column named and unitted after the field, e.g. "distance" in "m"; a column of
/// that name is replaced. Throws ValueError unless the field has one scalar per interval.
StackGrid withIntervalColumn(const StackGrid& model, const field::PointField& values,
                             const DistanceOptions& options = {});

} // namespace strata::algebra
