#pragma once
// Private helpers shared by the zonal and global operators: the horizontal-units check and
// "the same stacks with one more property column", built with the parallel stack builder.

#include "strata/core/StackBuilder.hpp"
#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <functional>
#include <string_view>

namespace strata::algebra::detail {

/// Threads to use for `requested` (0 = all cores).
unsigned threadCount(unsigned requested);

/// Throws UnsupportedError when the grid's SRS has horizontal axes in degrees: volumes (m3)
/// and distances (m) need x and y in metres. An empty or unrecognised SRS is taken as metric.
void requireMetricHorizontal(const Grid2D& grid, std::string_view operation);

/// Value of the new column on interval `interval` (index over the whole grid) of `cell`.
using ColumnValue = std::function<float(std::uint64_t cell, std::uint64_t interval)>;

/// `base` with every interval keeping its material, top and other property columns, plus a
/// column `column` holding value(cell, interval); a column of the same name in `base` is
/// replaced. Flags and voxel source are kept. Built with buildStackGrid (canonical).
StackGrid withColumn(const StackGrid& base, const PropertySpec& column, const ColumnValue& value,
                     unsigned threads);

} // namespace strata::algebra::detail
