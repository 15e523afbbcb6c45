#pragma once
/// @file Hyperfield.hpp
/// @brief A StackGrid seen as a hyperfield (Kjenstad 2013; thesis 4.4): an upper-level 2D
/// regular grid (F3) whose cells hold lower-level 1-D irregular tessellations (F1, the stacks).

#include "strata/field/GeoAtom.hpp"

#include <optional>

namespace strata::field {

/// One lower-level field: the 1-D tessellation of a stack, in world heights.
struct StackField {
    CellIndex cell;    ///< which cell of the upper grid
    double zBase;      ///< bottom of the first interval, metres above datum
    StackView stack;   ///< intervals, tops relative to zBase
    /// World height of the top of interval k, metres above datum.
    double topZ(std::size_t k) const { return zBase + double(stack.top[k]); }
    /// World height of the bottom of interval k, metres above datum.
    double bottomZ(std::size_t k) const { return k == 0 ? zBase : topZ(k - 1); }
};

/// Read-only hyperfield view over a StackGrid (the grid must outlive the view).
class StackHyperfield {
  public:
    /// View a grid.
    explicit StackHyperfield(const StackGrid& grid) : m_grid(grid) {}
    /// SBRT material fields are tessellation-based.
    static constexpr FieldKind kind() { return FieldKind::TessellationBased; }
    /// The upper-level F3 grid.
    const Grid2D& upper() const { return m_grid.grid(); }
    /// The lower-level field of a cell.
    StackField lower(CellIndex cell) const {
        return {cell, m_grid.zBase(), m_grid.stack(cell)};
    }
    /// The geo-atom at a point: f_m(p), unknown outside.
    MaterialAtom atom(const Point3& p) const { return {p, kMaterialProperty, m_grid.sample(p)}; }
    /// The representative geo-atom of interval k of a cell (thesis 4.4): the centroid of the
    /// interval's upper voxel, at top - dz/2 where dz is the source voxel height; for a model
    /// not made from voxels (or an interval thinner than dz), the interval's mid-height.
    MaterialAtom representative(CellIndex cell, std::size_t k) const;
    /// The underlying grid.
    const StackGrid& grid() const { return m_grid; }

  private:
    const StackGrid& m_grid;
};

/// The representative geo-atom of voxel (i, j, k) of a voxel geometry: its centroid.
Point3 voxelCentroid(const VoxelGeometry& geometry, std::uint32_t i, std::uint32_t j,
                     std::uint32_t k);

} // namespace strata::field
