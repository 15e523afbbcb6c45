#pragma once
// The map-algebra baselines: the same operations as naive loops over a dense uint8 volume
// (x fastest, then y, then z), which is what a voxel GIS does.

#include "strata/core/VoxelVolume.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace strata::bench {

/// Label lookup table: out label of each in label.
using LabelMap = std::array<std::uint8_t, 256>;

/// Every voxel through a lookup table (reclassification).
std::vector<std::uint8_t> voxelReclass(const VoxelVolume& v, const LabelMap& map);

/// Per voxel: b's label where b == `winner`, else a's (thesis equation 4.3).
std::vector<std::uint8_t> voxelOverlay(const VoxelVolume& a, const std::vector<std::uint8_t>& b,
                                       std::uint8_t winner);

/// Voxels of `label` set to `unknown` (layer removal without collapse).
std::vector<std::uint8_t> voxelRemove(const VoxelVolume& v, std::uint8_t label, std::uint8_t unknown);

/// Per zone label (0-255): voxels of the zone, and of those the ones with `label`.
struct ZoneCounts {
    std::array<std::uint64_t, 256> zone{};    ///< voxels per zone
    std::array<std::uint64_t, 256> matching{}; ///< voxels per zone holding the label
};
/// Zonal count: zones from a congruent label volume of the same geometry.
ZoneCounts voxelZonal(const VoxelVolume& v, const std::vector<std::uint8_t>& zones,
                      std::uint8_t label);

/// Level of detail by `factor` in x and y: per output column and layer the label covering
/// most of the factor x factor voxels, ties to the smallest label; factor 1-8. Output
/// nx/f x ny/f x nz.
std::vector<std::uint8_t> voxelMajority(const VoxelVolume& v, std::uint32_t factor);

} // namespace strata::bench
