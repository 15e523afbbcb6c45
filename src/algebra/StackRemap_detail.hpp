#pragma once
// Private to the algebra layer: build a grid whose every cell copies one input stack (or is
// empty), the common core of the geometrical transformations.

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <functional>
#include <optional>

namespace strata::algebra::detail {

/// The input cell whose stack output cell `cell` copies, or nothing for an empty stack.
using SourceCellFn = std::function<std::optional<std::uint64_t>(std::uint64_t cell)>;

/// A grid on `outGrid` with base `zBaseM` (metres above datum) whose cell c holds the stack
/// (materials, tops, property values, flags) of input cell source(c); materials, property
/// columns and the voxel source are the input's. Built in parallel by buildStackGrid.
StackGrid remapStacks(const StackGrid& in, const Grid2D& outGrid, double zBaseM,
                      const SourceCellFn& source, unsigned threads);

} // namespace strata::algebra::detail
