// f_m(x, y, z) of thesis 4.4: pick the stack from (x, y), then the interval from z.

#include "strata/core/StackGrid.hpp"

#include <algorithm>
#include <array>

namespace strata {

std::size_t StackView::intervalAt(double h) const {
    const std::size_t n = top.size();
    // Interval k spans (top[k-1], top[k]]: at or below the base there is nothing.
    if (!(h > 0.0)) return n;
    if (n <= 16) {
        for (std::size_t k = 0; k < n; ++k)
            if (h <= double(top[k])) return k;
        return n;
    }
    auto it = std::lower_bound(top.begin(), top.end(), h,
                               [](float t, double v) { return double(t) < v; });
    return std::size_t(it - top.begin());
}

MaterialId StackView::materialAt(double h) const {
    auto k = intervalAt(h);
    return k < size() ? material[k] : kUnknownMaterial;
}

MaterialId StackGrid::sample(const Point3& p) const {
    auto c = m_grid.cellAt(p.x, p.y);
    if (!c) return kUnknownMaterial;
    auto s = stack(*c);
    // Fetch the materials while the tops are scanned: two cache misses overlap.
    __builtin_prefetch(s.material.data());
    return s.materialAt(p.z - m_zBase);
}

void StackGrid::sample(std::span<const Point3> points, std::span<MaterialId> out) const {
    // Three-stage software pipeline: locate the cell and prefetch its offset; D points later
    // read the offset and prefetch the stack; D points after that scan it. With 2D lookups in
    // flight the cache misses overlap instead of adding up.
    constexpr std::size_t D = 8;
    constexpr std::uint64_t kOutside = UINT64_MAX;
    std::array<std::uint64_t, 2 * D> cell{};
    std::array<std::uint64_t, 2 * D> begin{};
    std::array<std::uint64_t, 2 * D> end{};
    const std::size_t n = std::min(points.size(), out.size());
    const bool narrow = m_offsets.width() == OffsetWidth::Narrow32;
    const void* offsetBase = narrow ? static_cast<const void*>(m_offsets.narrow().data())
                                    : static_cast<const void*>(m_offsets.wide().data());
    const std::size_t offsetSize = narrow ? 4 : 8;
    for (std::size_t t = 0; t < n + 2 * D; ++t) {
        // Stages run oldest first: the slot the scan frees is the one the locator refills.
        if (t >= 2 * D) {
            std::size_t q = t - 2 * D;
            std::size_t s = q % (2 * D);
            if (cell[s] == kOutside) {
                out[q] = kUnknownMaterial;
            } else {
                StackView v{{m_material.data() + begin[s], end[s] - begin[s]},
                            {m_top.data() + begin[s], end[s] - begin[s]}};
                out[q] = v.materialAt(points[q].z - m_zBase);
            }
        }
        if (t >= D && t - D < n) {
            std::size_t s = (t - D) % (2 * D);
            if (cell[s] != kOutside) {
                begin[s] = m_offsets[cell[s]];
                end[s] = m_offsets[cell[s] + 1];
                if (end[s] > begin[s]) {
                    __builtin_prefetch(m_top.data() + begin[s]);
                    __builtin_prefetch(m_material.data() + begin[s]);
                }
            }
        }
        if (t < n) {
            auto c = m_grid.cellAt(points[t].x, points[t].y);
            auto& slot = cell[t % (2 * D)];
            slot = c ? m_grid.cellNumber(*c) : kOutside;
            if (c)
                __builtin_prefetch(static_cast<const char*>(offsetBase) + slot * offsetSize);
        }
    }
}

} // namespace strata
