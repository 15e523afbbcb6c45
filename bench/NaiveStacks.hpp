#pragma once
// The baseline SBR: what a straightforward implementation does. One thread walks each column
// and pushes {u16 material, u16 top voxel} records, offsets in u32 (the thesis table 3.1
// layout).

#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelVolume.hpp"

#include <cstdint>
#include <vector>

namespace strata::bench {

/// One naive interval: material label and top voxel index, 16 bits each.
struct NaiveInterval {
    std::uint16_t material;
    std::uint16_t top;
};

/// The naive SBR.
struct NaiveStacks {
    std::vector<std::uint32_t> offsets;    ///< ncells + 1
    std::vector<NaiveInterval> intervals;  ///< stack after stack
    Grid2D grid;                           ///< horizontal grid
    double zBase = 0, dz = 1;              ///< vertical axis
    /// Bytes of both arrays.
    std::uint64_t bytes() const { return offsets.size() * 4 + intervals.size() * 4; }
    /// Material label at a point (0 outside), linear scan of the stack.
    std::uint16_t sample(const Point3& p) const;
};

/// Column-walk run-length encoder, single-threaded, any order (columns read with stride).
NaiveStacks naiveEncode(const VoxelVolume& v);

} // namespace strata::bench
