#pragma once
// Test helpers of the zonal and distance tests: stacks from lists, random voxel columns, and
// the voxel oracle's view of a model (toVoxels, labels mapped back to material ids).

#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"

#include <cstdint>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

namespace strata::test {

/// One stack as <material, top above z_base> pairs, bottom first.
using StackList = std::vector<std::pair<MaterialId, float>>;

/// A grid of the given stacks (cell order), built with the parallel builder.
inline StackGrid stacksOf(const Grid2D& grid, double zBaseM, const MaterialTable& materials,
                          const std::vector<StackList>& stacks) {
    StackBuildSpec spec;
    spec.grid = grid;
    spec.zBase = zBaseM;
    spec.materials = materials;
    return buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        for (auto [m, t] : stacks[c])
            sink.push(m, t);
    });
}

/// A table of materials named by the given names (ids 1, 2, ...), code = name.
inline MaterialTable tableOf(std::initializer_list<const char*> names) {
    MaterialTable t;
    for (auto n : names)
        t.add({n, n, std::nullopt});
    return t;
}

/// A grid of nx x ny cells of dx x dy from (x0, y0).
inline Grid2D gridOf(std::uint32_t nx, std::uint32_t ny, double dx = 1.0, double dy = 1.0,
                     double x0 = 0.0, double y0 = 0.0) {
    Grid2D g;
    g.x0 = x0;
    g.y0 = y0;
    g.dx = dx;
    g.dy = dy;
    g.nx = nx;
    g.ny = ny;
    return g;
}

/// A volume of random labels in [0, labels) (0 = nodata) drawn by a fixed generator.
inline VoxelVolume randomVolume(const Grid2D& grid, double zBaseM, double dzM, std::uint32_t nz,
                                int labels, std::uint64_t seed) {
    VoxelGeometry geo{grid, zBaseM, dzM, nz};
    auto v = VoxelVolume::allocate(geo, VoxelType::UInt8, VoxelOrder::XFastest);
    v.nodata = 0;
    std::uint64_t s = seed * 0x9E3779B97F4A7C15ull + 1;
    for (std::uint32_t k = 0; k < nz; ++k)
        for (std::uint32_t j = 0; j < grid.ny; ++j)
            for (std::uint32_t i = 0; i < grid.nx; ++i) {
                s = s * 6364136223846793005ull + 1442695040888963407ull;
                // Runs of equal labels (about 3 voxels long) make multi-voxel intervals.
                if ((s >> 60) < 11 && k > 0)
                    v.setLabel(i, j, k, v.label(i, j, k - 1));
                else
                    v.setLabel(i, j, k, std::int64_t((s >> 33) % std::uint64_t(labels)));
            }
    return v;
}

/// The model as voxels of height dz from its z_base, with material ids per voxel.
struct VoxelIds {
    std::uint32_t nx = 0, ny = 0, nz = 0;
    double zBase = 0.0, dz = 1.0;
    std::vector<MaterialId> ids; ///< i + nx (j + ny k)
    /// Id of voxel (i, j, k); unknown for k outside [0, nz).
    MaterialId at(std::uint32_t i, std::uint32_t j, std::int64_t k) const {
        if (k < 0 || k >= std::int64_t(nz))
            return kUnknownMaterial;
        return ids[i + std::size_t(nx) * (j + std::size_t(ny) * std::size_t(k))];
    }
};

/// toVoxels of the model (codes are integer labels), mapped back to material ids.
inline VoxelIds voxelIds(const StackGrid& model, double dzM) {
    VoxelSpec spec;
    spec.dz = dzM;
    spec.type = VoxelType::Int32;
    spec.nodata = -1;
    auto vox = toVoxels(model, spec);
    auto labels = materialLabels(model.materials(), spec.type, spec.nodata);
    std::map<std::int64_t, MaterialId> idOf;
    for (std::size_t id = labels.size(); id-- > 1;)
        idOf[labels[id]] = MaterialId(id);
    idOf[spec.nodata] = kUnknownMaterial;
    VoxelIds out{model.grid().nx, model.grid().ny, vox.geometry.nz, model.zBase(), dzM, {}};
    out.ids.resize(vox.geometry.voxelCount());
    for (std::uint32_t k = 0; k < out.nz; ++k)
        for (std::uint32_t j = 0; j < out.ny; ++j)
            for (std::uint32_t i = 0; i < out.nx; ++i)
                out.ids[i + std::size_t(out.nx) * (j + std::size_t(out.ny) * k)] =
                    idOf.at(vox.label(i, j, k));
    return out;
}

/// True if the two float arrays hold the same bits (NaN equal to NaN).
inline bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

} // namespace strata::test
