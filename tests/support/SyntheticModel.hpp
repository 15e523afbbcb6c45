#pragma once
// Deterministic synthetic layered voxel models for tests and benchmarks: gently folded
// formations that pinch out, with lens-shaped bodies, like a GeoTOP block.

#include "strata/core/VoxelVolume.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strata::test {

/// Parameters of a synthetic layered model.
struct LayeredSpec {
    std::uint32_t nx = 20, ny = 20, nz = 40; ///< voxel counts
    double x0 = 100000.0, y0 = 450000.0;     ///< south-west corner, metres (RD-like)
    double dx = 100.0, dy = 100.0;           ///< cell size, metres
    double zBase = -50.0, dz = 0.5;          ///< bottom and voxel height, metres
    std::string srs = "EPSG:7415";           ///< SRS identifier
    std::uint32_t layers = 8;                ///< formations between base and ground
    std::uint32_t lenses = 4;                ///< lens bodies inside the formations
    VoxelType type = VoxelType::UInt8;       ///< label type
    VoxelOrder order = VoxelOrder::XFastest; ///< memory order
    std::optional<std::int64_t> nodata;      ///< if set, voxels above ground hold it (air)
    std::vector<std::int64_t> palette;       ///< label per formation (cycled); default 1..9
    std::uint64_t seed = 1;                  ///< generator seed
};

/// Build the volume (parallel; same spec, same bytes).
VoxelVolume makeLayeredVolume(const LayeredSpec& spec);

/// Top voxel index (exclusive) of each formation, bottom first, in column (i, j): the
/// horizons of makeLayeredVolume without its lenses (what a borehole log would name).
std::vector<std::uint32_t> formationTops(const LayeredSpec& spec, std::uint32_t i,
                                         std::uint32_t j);

/// Thesis dataset sizes (table 3.1): A 200x250x320, B 400x500x400, C 800x1000x800, uint8.
LayeredSpec thesisDataset(char name);

/// The GeoTOP lithoklasse legend (codes 0-9 with names and the TNO colours).
Legend geotopLithoklasseLegend();

} // namespace strata::test
