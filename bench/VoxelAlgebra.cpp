#include "VoxelAlgebra.hpp"

#include <algorithm>

namespace strata::bench {

std::vector<std::uint8_t> voxelReclass(const VoxelVolume& v, const LabelMap& map) {
    std::vector<std::uint8_t> out(v.data.size());
    for (std::size_t k = 0; k < v.data.size(); ++k) out[k] = map[v.data[k]];
    return out;
}

std::vector<std::uint8_t> voxelOverlay(const VoxelVolume& a, const std::vector<std::uint8_t>& b,
                                       std::uint8_t winner) {
    std::vector<std::uint8_t> out(a.data.size());
    for (std::size_t k = 0; k < a.data.size(); ++k) out[k] = b[k] == winner ? b[k] : a.data[k];
    return out;
}

std::vector<std::uint8_t> voxelRemove(const VoxelVolume& v, std::uint8_t label,
                                      std::uint8_t unknown) {
    std::vector<std::uint8_t> out(v.data.size());
    for (std::size_t k = 0; k < v.data.size(); ++k) out[k] = v.data[k] == label ? unknown : v.data[k];
    return out;
}

ZoneCounts voxelZonal(const VoxelVolume& v, const std::vector<std::uint8_t>& zones,
                      std::uint8_t label) {
    ZoneCounts c;
    for (std::size_t k = 0; k < v.data.size(); ++k) {
        ++c.zone[zones[k]];
        c.matching[zones[k]] += v.data[k] == label;
    }
    return c;
}

std::vector<std::uint8_t> voxelMajority(const VoxelVolume& v, std::uint32_t f) {
    const auto& g = v.geometry;
    const std::uint32_t nx = g.grid.nx / f, ny = g.grid.ny / f, nz = g.nz;
    std::vector<std::uint8_t> out(std::size_t(nx) * ny * nz);
    std::array<std::uint32_t, 256> count{};
    for (std::uint32_t k = 0; k < nz; ++k)
        for (std::uint32_t j = 0; j < ny; ++j)
            for (std::uint32_t i = 0; i < nx; ++i) {
                std::uint8_t labels[64] = {};
                std::uint32_t n = 0;
                for (std::uint32_t b = 0; b < f; ++b)
                    for (std::uint32_t a = 0; a < f; ++a)
                        labels[n++] = v.data[v.index(i * f + a, j * f + b, k)];
                std::uint8_t best = labels[0];
                for (std::uint32_t q = 0; q < n; ++q) ++count[labels[q]];
                for (std::uint32_t q = 0; q < n; ++q)
                    if (count[labels[q]] > count[best] ||
                        (count[labels[q]] == count[best] && labels[q] < best))
                        best = labels[q];
                for (std::uint32_t q = 0; q < n; ++q) count[labels[q]] = 0;
                out[i + std::size_t(nx) * (j + std::size_t(ny) * k)] = best;
            }
    return out;
}

} // namespace strata::bench
