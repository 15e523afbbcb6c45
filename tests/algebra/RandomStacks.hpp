#pragma once
// Random small stack grids for the algebra voxel-oracle tests: tops on a regular voxel axis
// (so toVoxels is exact), unknown intervals in the middle of stacks, optional properties.

#include "strata/core/StackBuilder.hpp"

#include <cstdint>
#include <optional>
#include <random>
#include <string>

namespace strata::test {

/// Shape of a random grid.
struct RandomStacksSpec {
    std::uint32_t nx = 4, ny = 4;   ///< cells
    std::uint32_t materials = 3;    ///< known materials, ids 1..materials, codes = ids
    std::uint32_t maxIntervals = 6; ///< at most this many intervals per stack
    double dzM = 0.5;               ///< voxel height: every top is a multiple of it, metres
    bool properties = false;        ///< add a "density" column of random values
    bool flags = false;             ///< add random borehole flags
    std::uint64_t seed = 1;         ///< generator seed
    /// Geometry (its nx, ny win over the fields above); default 10 x 20 m cells in UTM 31N.
    std::optional<Grid2D> grid;
};

/// A random canonical grid with materials coded "1".."materials" (so voxel labels are ids).
inline StackGrid randomStacks(const RandomStacksSpec& r) {
    StackBuildSpec spec;
    spec.grid = r.grid ? *r.grid : Grid2D{1000.0, 2000.0, 10.0, 20.0, r.nx, r.ny, "EPSG:32631"};
    spec.zBase = -30.0;
    for (std::uint32_t m = 1; m <= r.materials; ++m)
        spec.materials.add({"m" + std::to_string(m), std::to_string(m), std::nullopt});
    if (r.properties)
        spec.properties.push_back({"density", "kg/m3"});
    spec.cellFlags = r.flags;
    spec.threads = 1;
    return buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        std::mt19937_64 rng(r.seed * 1000003u + cell);
        const auto n = std::uint32_t(rng() % (r.maxIntervals + 1));
        std::uint32_t voxel = 0;
        for (std::uint32_t k = 0; k < n; ++k) {
            voxel += 1 + std::uint32_t(rng() % 3);
            const auto m = MaterialId(rng() % (r.materials + 1)); // 0 = unknown, mid-stack
            const float value = float(rng() % 1000) / 8.0f;
            sink.push(m, float(voxel * r.dzM), std::span<const float>(&value, r.properties));
        }
        if (r.flags)
            sink.setFlags(std::uint8_t(rng() % 4 == 0 ? 0 : kCellFlagBorehole));
    });
}

} // namespace strata::test
