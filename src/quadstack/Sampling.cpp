// QuadStack sampling (thesis 5.3, algorithm 2), stack and box extraction.

#include "strata/quadstack/QuadStack.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace strata::quadstack {

float QuadStack::entryHeight(std::uint32_t e, std::uint32_t i, std::uint32_t j) const {
    const std::uint32_t hf = m_entryHeightfield[e];
    const auto& o = m_heightfieldOrigin[hf];
    return m_heightfields.at(hf, i - o[0], j - o[1]);
}

MaterialId QuadStack::sampleCell(std::uint32_t i, std::uint32_t j, double h) const {
    // Interval k spans (top[k-1], top[k]]: at or below the base there is nothing.
    if (!(h > 0.0) || m_nodes.empty()) return kUnknownMaterial;
    std::uint32_t n = 0;
    CellRect rect = rootRect();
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
        if (!descend || node.isLeaf()) return kUnknownMaterial;
        const std::uint32_t c = rect.childAt(i, j);
        rect = rect.child(c);
        n = node.firstChild + c;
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

void QuadStack::pathTo(std::uint32_t i, std::uint32_t j, std::vector<PathStep>& path) const {
    path.clear();
    if (m_nodes.empty()) return;
    PathStep step{0, rootRect()};
    for (;;) {
        path.push_back(step);
        const Node& node = m_nodes[step.node];
        if (node.isLeaf()) return;
        const std::uint32_t c = step.rect.childAt(i, j);
        step = {node.firstChild + c, step.rect.child(c)};
    }
}

void QuadStack::collectStack(std::span<const PathStep> path, std::uint32_t i,
                             std::uint32_t j, std::vector<MaterialId>& material,
                             std::vector<float>& top) const {
    // Every interval of the cell is a terminal entry of exactly one node on its path.
    thread_local std::vector<std::pair<float, MaterialId>> found;
    found.clear();
    for (const PathStep& step : path) {
        const Node& node = m_nodes[step.node];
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
    thread_local std::vector<PathStep> path;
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
    // Reuse the cached path while the cell stays in its leaf; else descend from the root.
    if (m_path.empty() || !m_path.back().rect.contains(i, j)) m_qs->pathTo(i, j, m_path);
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
