#include "NaiveStacks.hpp"

#include <cmath>

namespace strata::bench {

NaiveStacks naiveEncode(const VoxelVolume& v) {
    NaiveStacks s;
    s.grid = v.geometry.grid;
    s.zBase = v.geometry.zBase;
    s.dz = v.geometry.dz;
    const auto cells = v.geometry.grid.cellCount();
    const std::uint32_t nz = v.geometry.nz;
    const std::uint64_t stride = v.order == VoxelOrder::ZFastest ? 1 : cells;
    const std::uint8_t* d = v.data.data();
    s.offsets.reserve(cells + 1);
    s.offsets.push_back(0);
    for (std::uint64_t c = 0; c < cells; ++c) {
        const std::uint8_t* col = d + (v.order == VoxelOrder::ZFastest ? c * nz : c);
        std::uint8_t cur = col[0];
        for (std::uint32_t k = 1; k < nz; ++k) {
            std::uint8_t x = col[k * stride];
            if (x != cur) {
                s.intervals.push_back({cur, std::uint16_t(k)});
                cur = x;
            }
        }
        s.intervals.push_back({cur, std::uint16_t(nz)});
        s.offsets.push_back(std::uint32_t(s.intervals.size()));
    }
    return s;
}

std::uint16_t NaiveStacks::sample(const Point3& p) const {
    auto c = grid.cellAt(p.x, p.y);
    if (!c) return 0;
    double h = (p.z - zBase) / dz;
    if (!(h > 0)) return 0;
    auto cell = grid.cellNumber(*c);
    for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k)
        if (h <= intervals[k].top) return intervals[k].material;
    return 0;
}

} // namespace strata::bench
