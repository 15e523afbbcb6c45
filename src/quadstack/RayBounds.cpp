// Bounds and effective gstacks for ray casting a QuadStack (see RayBounds.hpp).

#include "strata/quadstack/RayBounds.hpp"

#include <algorithm>
#include <limits>

namespace strata::quadstack {

void effectiveGstack(const QuadStack& qs, std::span<const std::uint32_t> parent,
                     std::uint32_t node, const CellRect& rect, std::vector<std::uint32_t>& out) {
    const Node& cn = qs.nodes()[node];
    out.clear();
    if (cn.entryCount == 0) {
        out.assign(parent.begin(), parent.end());
        return;
    }
    // The parent's *-intervals are what the node's entries stand for; the order is the same
    // in every cell of the node, so one cell decides it.
    const auto mats = qs.entryMaterials();
    const std::uint32_t i = rect.x0, j = rect.y0;
    std::size_t p = 0;
    const auto skipStars = [&] {
        while (p < parent.size() && mats[parent[p]] == kStar) ++p;
    };
    skipStars();
    for (std::uint32_t e = cn.entryBegin; e < cn.entryBegin + cn.entryCount; ++e) {
        const float h = qs.entryHeight(e, i, j);
        // On equal heights the parent's entry is the lower (a zero-thickness *-interval of
        // the node sits on it).
        while (p < parent.size() && qs.entryHeight(parent[p], i, j) <= h) {
            out.push_back(parent[p++]);
            skipStars();
        }
        out.push_back(e);
    }
    for (; p < parent.size(); skipStars()) out.push_back(parent[p++]);
}

RayBounds computeRayBounds(const QuadStack& qs) {
    RayBounds b;
    const auto nodes = qs.nodes();
    const auto rects = qs.nodeRects();
    const auto hfOf = qs.entryHeightfields();
    const auto owners = qs.heightfieldOwners();
    const auto& pool = qs.heightfields();
    const std::size_t entries = hfOf.size();
    std::vector<std::uint32_t> entryNode(entries);
    for (std::uint32_t n = 0; n < nodes.size(); ++n)
        std::fill_n(entryNode.begin() + nodes[n].entryBegin, nodes[n].entryCount, n);
    const auto height = [&](std::uint32_t e, std::uint32_t i, std::uint32_t j) {
        return qs.entryHeight(e, i, j);
    };

    // Min and max of every entry's heights over its node: each heightfield decoded once, for
    // all the entries that read a quadrant of it.
    std::vector<std::uint32_t> byHfBegin(pool.size() + 1, 0), byHf(entries);
    for (std::uint32_t e = 0; e < entries; ++e) ++byHfBegin[hfOf[e] + 1];
    for (std::size_t h = 0; h < pool.size(); ++h) byHfBegin[h + 1] += byHfBegin[h];
    {
        auto fill = byHfBegin;
        for (std::uint32_t e = 0; e < entries; ++e) byHf[fill[hfOf[e]]++] = e;
    }
    b.entryMin.assign(entries, 0.0f);
    b.entryMax.assign(entries, 0.0f);
#pragma omp parallel for schedule(dynamic, 16)
    for (std::int64_t h = 0; h < std::int64_t(pool.size()); ++h) {
        thread_local std::vector<float> values;
        const auto hf = std::uint32_t(h);
        const std::uint32_t w = pool.width(hf);
        values.resize(std::size_t(w) * pool.height(hf));
        pool.decode(hf, values);
        const CellRect& o = rects[owners[hf]];
        for (std::uint32_t k = byHfBegin[hf]; k < byHfBegin[hf + 1]; ++k) {
            const std::uint32_t e = byHf[k];
            const CellRect& r = rects[entryNode[e]];
            float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
            for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
                for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                    const float v = values[std::size_t(j - o.y0) * w + (i - o.x0)];
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            b.entryMin[e] = lo;
            b.entryMax[e] = hi;
        }
    }

    // Effective gstacks, top-down.
    std::vector<std::vector<std::uint32_t>> eff(nodes.size());
    if (!nodes.empty())
        for (std::uint32_t e = 0; e < nodes[0].entryCount; ++e) eff[0].push_back(nodes[0].entryBegin + e);
    for (std::uint32_t n = 0; n < nodes.size(); ++n) {
        if (nodes[n].isLeaf()) continue;
        for (std::uint32_t c = 0; c < rects[n].childCount(); ++c) {
            const std::uint32_t child = nodes[n].firstChild + c;
            effectiveGstack(qs, eff[n], child, rects[child], eff[child]);
        }
    }
    b.effectiveBegin.assign(nodes.size() + 1, 0);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        const bool keep = !nodes[n].isLeaf() || n == 0;
        b.effectiveBegin[n + 1] = b.effectiveBegin[n] + (keep ? std::uint32_t(eff[n].size()) : 0);
        if (keep) b.effective.insert(b.effective.end(), eff[n].begin(), eff[n].end());
    }

    // Highest top per node: at a leaf the top of each column's last interval, above it the
    // largest of the children's.
    b.nodeTop.assign(nodes.size(), 0.0f);
    b.cellTop.assign(qs.cellCount(), 0.0f);
    const std::uint64_t nx = qs.grid().nx;
    for (std::size_t n = nodes.size(); n-- > 0;) {
        const CellRect& r = rects[n];
        float top = 0.0f;
        if (nodes[n].isLeaf()) {
            const auto& list = eff[n];
            if (!list.empty())
                for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
                    for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                        const float h = height(list.back(), i, j);
                        b.cellTop[i + nx * j] = h;
                        top = std::max(top, h);
                    }
        } else {
            for (std::uint32_t c = 0; c < r.childCount(); ++c)
                top = std::max(top, b.nodeTop[nodes[n].firstChild + c]);
        }
        b.nodeTop[n] = top;
    }
    return b;
}

} // namespace strata::quadstack
