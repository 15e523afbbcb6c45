#pragma once
// Thesis-sized synthetic volumes, generated once per process and cached.

#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelVolume.hpp"

#include <algorithm>
#include <cmath>

namespace strata::bench {

/// Dataset A, B or C (thesis table 3.1 sizes, uint8) in the given order; cached.
const VoxelVolume& dataset(char name, VoxelOrder order);

/// The label of an x-fastest uint8 volume at a point, by the StackGrid's cell rules
/// (half-open voxels) without bounds checks beyond clamping: the dense baseline of sampling.
inline std::uint8_t denseLabelAt(const VoxelVolume& v, const Point3& p) {
    const auto& g = v.geometry.grid;
    const auto i = std::min<std::uint64_t>(std::uint64_t((p.x - g.x0) / g.dx), g.nx - 1);
    const auto j = std::min<std::uint64_t>(std::uint64_t((p.y - g.y0) / g.dy), g.ny - 1);
    const double h = std::ceil((p.z - v.geometry.zBase) / v.geometry.dz) - 1;
    const auto k = std::min<std::uint64_t>(std::uint64_t(std::max(h, 0.0)), v.geometry.nz - 1);
    return v.data[i + g.nx * (j + g.ny * k)];
}

} // namespace strata::bench
