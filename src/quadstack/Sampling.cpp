// QuadStack sampling (thesis 5.3, algorithm 2), stack and box extraction.

#include "strata/quadstack/QuadStack.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace strata::quadstack {

std::uint32_t QuadStack::childOf(const Node& n, std::uint32_t i, std::uint32_t j) const {
    const bool east = i >= n.x0 + (n.width + 1) / 2;
    const bool north = j >= n.y0 + (n.height + 1) / 2;
    if (n.childCount == 4) return n.firstChild + std::uint32_t(east) + 2 * std::uint32_t(north);
    return n.firstChild + std::uint32_t(n.width > 1 ? east : north);
}

float QuadStack::entryHeight(std::uint32_t e, std::uint32_t i, std::uint32_t j) const {
    const std::uint32_t hf = m_entryHeightfield[e];
    const Node& o = m_nodes[m_heightfieldOwner[hf]];
    return m_heightfields.at(hf, i - o.x0, j - o.y0);
}

MaterialId QuadStack::sampleCell(std::uint32_t i, std::uint32_t j, double h) const {
    // Interval k spans (top[k-1], top[k]]: at or below the base there is nothing.
    if (!(h > 0.0) || m_nodes.empty()) return kUnknownMaterial;
    std::uint32_t n = 0;
    for (;;) {
        const Node& node = m_nodes[n];
        bool descend = node.entryCount == 0;
        for (std::uint32_t e = node.entryBegin; e < node.entryBegin + node.entryCount; ++e) {
            if (double(entryHeight(e, i, j)) >= h) {
                if (m_entryMaterial[e] != kStar) return m_entryMaterial[e];
                descend = true;
                break;
            }
        }
        if (!descend || node.childCount == 0) return kUnknownMaterial;
        n = childOf(node, i, j);
    }
}

MaterialId QuadStack::sample(const Point3& p) const {
    auto c = m_grid.cellAt(p.x, p.y);
    return c ? sampleCell(c->i, c->j, p.z - m_zBase) : kUnknownMaterial;
}

void QuadStack::sample(std::span<const Point3> points, std::span<MaterialId> out) const {
    const auto n = std::int64_t(std::min(points.size(), out.size()));
#pragma omp parallel for schedule(static, 4096)
    for (std::int64_t k = 0; k < n; ++k) out[std::size_t(k)] = sample(points[std::size_t(k)]);
}

void QuadStack::pathTo(std::uint32_t i, std::uint32_t j, std::vector<std::uint32_t>& path) const {
    path.clear();
    if (m_nodes.empty()) return;
    for (std::uint32_t n = 0;;) {
        path.push_back(n);
        if (m_nodes[n].childCount == 0) return;
        n = childOf(m_nodes[n], i, j);
    }
}

void QuadStack::collectStack(std::span<const std::uint32_t> path, std::uint32_t i,
                             std::uint32_t j, std::vector<MaterialId>& material,
                             std::vector<float>& top) const {
    // Every interval of the cell is a terminal entry of exactly one node on its path.
    thread_local std::vector<std::pair<float, MaterialId>> found;
    found.clear();
    for (std::uint32_t n : path) {
        const Node& node = m_nodes[n];
        for (std::uint32_t e = node.entryBegin; e < node.entryBegin + node.entryCount; ++e)
            if (m_entryMaterial[e] != kStar)
                found.emplace_back(entryHeight(e, i, j), m_entryMaterial[e]);
    }
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    material.clear();
    top.clear();
    for (const auto& [t, m] : found) {
        material.push_back(m);
        top.push_back(t);
    }
}

void QuadStack::stackAt(std::uint32_t i, std::uint32_t j, std::vector<MaterialId>& material,
                        std::vector<float>& top) const {
    thread_local std::vector<std::uint32_t> path;
    pathTo(i, j, path);
    collectStack(path, i, j, material, top);
}

StackGrid QuadStack::extract(std::uint32_t i0, std::uint32_t j0, std::uint32_t ni,
                             std::uint32_t nj) const {
    if (std::uint64_t(i0) + ni > m_grid.nx || std::uint64_t(j0) + nj > m_grid.ny)
        throw ValueError("box of cells [" + std::to_string(i0) + ", " + std::to_string(i0 + ni) +
                         ") x [" + std::to_string(j0) + ", " + std::to_string(j0 + nj) +
                         ") is outside the " + std::to_string(m_grid.nx) + " x " +
                         std::to_string(m_grid.ny) + " grid");
    StackBuildSpec spec;
    spec.grid = m_grid;
    spec.grid.x0 = m_grid.x0 + double(i0) * m_grid.dx;
    spec.grid.y0 = m_grid.y0 + double(j0) * m_grid.dy;
    spec.grid.nx = ni;
    spec.grid.ny = nj;
    spec.zBase = m_zBase;
    spec.materials = m_materials;
    spec.cellFlags = !m_cellFlags.empty();
    StackGrid out = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        thread_local std::vector<MaterialId> material;
        thread_local std::vector<float> top;
        const std::uint32_t i = i0 + std::uint32_t(c % ni), j = j0 + std::uint32_t(c / ni);
        stackAt(i, j, material, top);
        for (std::size_t k = 0; k < material.size(); ++k) sink.push(material[k], top[k]);
        if (!m_cellFlags.empty()) sink.setFlags(m_cellFlags[i + std::uint64_t(m_grid.nx) * j]);
    });
    out.setVoxelSource(m_voxelSource);
    return out;
}

StackGrid QuadStack::toStackGrid() const { return extract(0, 0, m_grid.nx, m_grid.ny); }

void Accessor::load(std::uint32_t i, std::uint32_t j) {
    const auto& nodes = m_qs->m_nodes;
    // Reuse the cached path while the cell stays in its leaf; else descend from the root.
    bool inLeaf = false;
    if (!m_path.empty()) {
        const Node& leaf = nodes[m_path.back()];
        inLeaf = i >= leaf.x0 && i < leaf.x0 + leaf.width && j >= leaf.y0 &&
                 j < leaf.y0 + leaf.height;
    }
    if (!inLeaf) m_qs->pathTo(i, j, m_path);
    m_qs->collectStack(m_path, i, j, m_material, m_top);
    m_cell = i + std::uint64_t(m_qs->m_grid.nx) * j;
}

MaterialId Accessor::sampleCell(std::uint32_t i, std::uint32_t j, double h) {
    if (m_qs->m_nodes.empty()) return kUnknownMaterial;
    if (i + std::uint64_t(m_qs->m_grid.nx) * j != m_cell) load(i, j);
    return StackView{m_material, m_top}.materialAt(h);
}

MaterialId Accessor::sample(const Point3& p) {
    auto c = m_qs->m_grid.cellAt(p.x, p.y);
    return c ? sampleCell(c->i, c->j, p.z - m_qs->m_zBase) : kUnknownMaterial;
}

} // namespace strata::quadstack
