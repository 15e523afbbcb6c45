#include "algebra/AlgebraOracle.hpp"

#include "strata/core/VoxelConversion.hpp"

#include <omp.h>

#include <random>

namespace strata::test {

SerialScope::SerialScope() : previous(omp_get_max_threads()) { omp_set_num_threads(1); }
SerialScope::~SerialScope() { omp_set_num_threads(previous); }

std::uint32_t NameVolume::intern(const std::string& name) {
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name)
            return std::uint32_t(k);
    names.push_back(name);
    return std::uint32_t(names.size() - 1);
}

NameVolume sampleNames(const StackGrid& grid, double zBase, double dz, std::uint32_t nz) {
    NameVolume v;
    v.grid = grid.grid();
    v.zBase = zBase;
    v.dz = dz;
    v.nz = nz;
    v.labels.resize(grid.cellCount() * nz);
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        const auto st = grid.stack(c);
        for (std::uint32_t k = 0; k < nz; ++k) {
            const double z = zBase + (k + 0.5) * dz;
            const auto m = st.materialAt(z - grid.zBase());
            v.labels[c * nz + k] =
                m == kUnknownMaterial ? 0 : v.intern(grid.materials().at(m).name);
        }
    }
    return v;
}

StackGrid stacksOf(const NameVolume& volume) {
    VoxelGeometry g{volume.grid, volume.zBase, volume.dz, volume.nz};
    auto vol = VoxelVolume::allocate(g, VoxelType::Int16, VoxelOrder::ZFastest);
    vol.nodata = 0;
    for (std::size_t k = 1; k < volume.names.size(); ++k)
        vol.legend[std::int64_t(k)] = Material{volume.names[k], "", std::nullopt};
    for (std::uint64_t c = 0; c < volume.grid.cellCount(); ++c) {
        const auto ij = volume.grid.cellIndex(c);
        for (std::uint32_t k = 0; k < volume.nz; ++k)
            vol.setLabel(ij.i, ij.j, k, volume.labels[c * volume.nz + k]);
    }
    return buildStacks(vol);
}

std::vector<std::vector<std::pair<std::string, float>>> namedStacks(const StackGrid& grid) {
    std::vector<std::vector<std::pair<std::string, float>>> out(grid.cellCount());
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        const auto st = grid.stack(c);
        for (std::size_t k = 0; k < st.size(); ++k)
            out[c].emplace_back(st.material[k] == kUnknownMaterial
                                    ? std::string("unknown")
                                    : grid.materials().at(st.material[k]).name,
                                st.top[k]);
    }
    return out;
}

std::string fieldDifference(const StackGrid& a, const StackGrid& b) {
    if (!(a.grid() == b.grid()))
        return "grids differ";
    if (a.zBase() != b.zBase())
        return "z_base " + std::to_string(a.zBase()) + " vs " + std::to_string(b.zBase());
    const auto sa = namedStacks(a), sb = namedStacks(b);
    for (std::size_t c = 0; c < sa.size(); ++c) {
        if (sa[c] == sb[c])
            continue;
        std::string d = "cell " + std::to_string(c) + ":";
        auto dump = [&](const auto& s) {
            std::string t;
            for (std::size_t k = 0; k < s.size() && k < 12; ++k)
                t += " <" + s[k].first + "," + std::to_string(s[k].second) + ">";
            if (s.size() > 12)
                t += " ... (" + std::to_string(s.size()) + ")";
            return t;
        };
        return d + dump(sa[c]) + "\n   vs" + dump(sb[c]);
    }
    return {};
}

VoxelVolume randomRuns(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz, std::uint32_t labels,
                       std::uint32_t maxRun, std::uint64_t seed, double dz, double zBase) {
    Grid2D grid{1000.0, 2000.0, 10.0, 20.0, nx, ny, ""};
    auto vol = VoxelVolume::allocate({grid, zBase, dz, nz}, VoxelType::UInt8, VoxelOrder::XFastest);
    vol.nodata = 0;
    std::mt19937_64 rng(seed);
    for (std::uint32_t j = 0; j < ny; ++j)
        for (std::uint32_t i = 0; i < nx; ++i) {
            std::uint32_t k = 0;
            while (k < nz) {
                const auto label = std::int64_t(rng() % (labels + 1));
                const auto run = std::uint32_t(1 + rng() % maxRun);
                for (std::uint32_t r = 0; r < run && k < nz; ++r, ++k)
                    vol.setLabel(i, j, k, label);
            }
        }
    return vol;
}

VoxelVolume enumeratedVolume(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz,
                             std::uint32_t labels, std::uint64_t number) {
    Grid2D grid{0.0, 0.0, 2.0, 3.0, nx, ny, ""};
    auto vol = VoxelVolume::allocate({grid, 0.0, 0.5, nz}, VoxelType::UInt8, VoxelOrder::XFastest);
    vol.nodata = 0;
    for (std::uint32_t k = 0; k < nz; ++k)
        for (std::uint32_t j = 0; j < ny; ++j)
            for (std::uint32_t i = 0; i < nx; ++i) {
                vol.setLabel(i, j, k, std::int64_t(number % (labels + 1)));
                number /= labels + 1;
            }
    return vol;
}

StackGrid handGrid(const Grid2D& grid, double zBase, const MaterialTable& table,
                   const std::vector<std::vector<HandInterval>>& stacks,
                   const std::vector<PropertySpec>& properties) {
    StackBuildSpec spec;
    spec.grid = grid;
    spec.zBase = zBase;
    spec.materials = table;
    spec.properties = properties;
    return buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        for (const auto& iv : stacks.at(cell))
            sink.push(iv.material, iv.top, iv.values);
    });
}

MaterialTable namedTable(const std::vector<std::string>& names) {
    MaterialTable t;
    for (std::size_t k = 0; k < names.size(); ++k)
        t.add({names[k], std::to_string(k + 1), std::nullopt});
    return t;
}

} // namespace strata::test
