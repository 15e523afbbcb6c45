#pragma once
// Shared by the subset operator tests: small synthetic models and their dense voxel oracles.

#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"

#include <string>
#include <utility>
#include <vector>

namespace strata::test {

/// A small layered model (labels 1..9, air above ground as nodata 0) and its stacks turned
/// back into dense voxels (toVoxels): the dense oracle every operator is checked against.
struct OracleModel {
    VoxelVolume volume; ///< toVoxels(grid): the dense labels
    StackGrid grid;     ///< the stacks of a synthetic layered volume
    /// Material id of the label of voxel (i, j, k) in `grid`'s table (0 for nodata).
    MaterialId idAt(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
        const auto label = volume.label(i, j, k);
        if (volume.nodata && label == *volume.nodata)
            return kUnknownMaterial;
        return *grid.materials().findByCode(std::to_string(label));
    }
};

/// makeLayeredVolume of an nx x ny x nz model with `seed`, and its stacks.
inline OracleModel oracleModel(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz,
                               std::uint64_t seed = 1) {
    LayeredSpec spec;
    spec.nx = nx;
    spec.ny = ny;
    spec.nz = nz;
    spec.seed = seed;
    spec.nodata = 0;
    spec.lenses = 3;
    OracleModel m{{}, buildStacks(makeLayeredVolume(spec))};
    // The oracle is the stacks turned back into dense voxels, as every operator test does.
    m.volume = toVoxels(m.grid, defaultVoxelSpec(m.grid));
    return m;
}

/// A grid of hand-made stacks: stacks[cell] lists <material, top above base> bottom to top.
inline StackGrid handGrid(Grid2D g, double zBase, std::size_t materialCount,
                          const std::vector<std::vector<std::pair<MaterialId, float>>>& stacks) {
    StackBuildSpec spec;
    spec.grid = g;
    spec.zBase = zBase;
    for (std::size_t m = 1; m < materialCount; ++m)
        spec.materials.add({"m" + std::to_string(m), std::to_string(m), std::nullopt});
    return buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        for (auto [id, top] : stacks[cell])
            sink.push(id, top);
    });
}

} // namespace strata::test
