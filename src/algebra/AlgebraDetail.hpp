#pragma once
// Private helpers shared by the zonal and global operators: the horizontal-units check and
// "the same stacks with one more property column", built with the parallel stack builder.

#include "strata/core/StackBuilder.hpp"
#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <string_view>

namespace strata::algebra::detail {

/// Threads to use for `requested` (0 = all cores).
unsigned threadCount(unsigned requested);

/// Throws UnsupportedError when the grid's SRS has horizontal axes in degrees: volumes (m3)
/// and distances (m) need x and y in metres. An empty or unrecognised SRS is taken as metric.
void requireMetricHorizontal(const Grid2D& grid, std::string_view operation);

/// Fills `values` with the new column's values on the intervals of `cell`, whose first has
/// index `first` over the whole grid (one call per cell, so the loop over a stack inlines).
using ColumnValues =
    std::function<void(std::uint64_t cell, std::uint64_t first, std::span<float> values)>;

/// `base` with every interval keeping its material, top and other property columns, plus a
/// column `column` holding the values that `fill` gives; a column of the same name in `base`
/// is replaced. Flags and voxel source are kept. Canonical: a canonical base is copied with
/// the column added, any other is rebuilt with buildStackGrid.
StackGrid withColumn(const StackGrid& base, const PropertySpec& column, const ColumnValues& fill,
                     unsigned threads);

} // namespace strata::algebra::detail
