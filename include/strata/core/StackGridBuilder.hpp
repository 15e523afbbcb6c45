#pragma once
/// @file StackGridBuilder.hpp
/// @brief Build a StackGrid stack by stack, in cell order.

#include "strata/core/StackGrid.hpp"

namespace strata {

/// Appends stacks in cell order (cell 0, 1, ...) and produces a validated StackGrid.
class StackGridBuilder {
  public:
    /// Start a grid; `zBaseM` is the base height of every stack, metres above datum.
    StackGridBuilder(Grid2D grid, double zBaseM, MaterialTable materials);
    /// Append the next cell's stack (tops in metres above z_base, strictly increasing).
    void appendStack(std::span<const MaterialId> material, std::span<const float> top);
    /// Number of stacks appended so far.
    std::uint64_t stacksAppended() const { return m_counts.size(); }
    /// Finish: throws ValueError unless every cell has a stack; validates the result.
    /// `narrowLimit` is the largest interval count stored with 32-bit offsets.
    StackGrid finish(std::uint64_t narrowLimit = UINT32_MAX);

  private:
    Grid2D m_grid;
    double m_zBase;
    MaterialTable m_materials;
    std::vector<std::uint64_t> m_counts;
    std::vector<MaterialId> m_material;
    std::vector<float> m_top;
};

} // namespace strata
