// QuadStack: assembly, validation, sizes.

#include "strata/quadstack/QuadStack.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <string>

namespace strata::quadstack {

QuadStack::QuadStack(Grid2D grid, double zBaseM, MaterialTable materials, std::vector<Node> nodes,
                     std::vector<MaterialId> entryMaterial,
                     std::vector<std::uint32_t> entryHeightfield,
                     std::vector<std::uint32_t> heightfieldOwner, HeightfieldPool heightfields)
    : m_grid(std::move(grid)), m_zBase(zBaseM), m_materials(std::move(materials)),
      m_nodes(std::move(nodes)), m_entryMaterial(std::move(entryMaterial)),
      m_entryHeightfield(std::move(entryHeightfield)),
      m_heightfieldOwner(std::move(heightfieldOwner)), m_heightfields(std::move(heightfields)) {
    deriveOrigins();
}

std::vector<CellRect> QuadStack::nodeRects() const {
    // Children come after their parent (validate() checks it), so one pass in index order
    // reaches every node; references that do not follow the rule are left for validate().
    std::vector<CellRect> rects(m_nodes.size());
    if (m_nodes.empty()) return rects;
    rects[0] = rootRect();
    for (std::size_t n = 0; n < m_nodes.size(); ++n) {
        const Node& node = m_nodes[n];
        const std::uint32_t count = rects[n].childCount();
        if (node.isLeaf() || node.firstChild <= n || count == 0 ||
            std::uint64_t(node.firstChild) + count > m_nodes.size())
            continue;
        for (std::uint32_t c = 0; c < count; ++c) rects[node.firstChild + c] = rects[n].child(c);
    }
    return rects;
}

void QuadStack::deriveOrigins() {
    const auto rects = nodeRects();
    m_heightfieldOrigin.assign(m_heightfieldOwner.size(), {0, 0});
    for (std::size_t h = 0; h < m_heightfieldOwner.size(); ++h)
        if (m_heightfieldOwner[h] < rects.size())
            m_heightfieldOrigin[h] = {rects[m_heightfieldOwner[h]].x0, rects[m_heightfieldOwner[h]].y0};
}

void QuadStack::setCellFlags(std::vector<std::uint8_t> flags) {
    if (!flags.empty() && flags.size() != cellCount())
        throw ValueError("QuadStack cell flags: " + std::to_string(flags.size()) +
                         " values for " + std::to_string(cellCount()) + " cells");
    m_cellFlags = std::move(flags);
}

std::uint64_t QuadStack::intervalCount() const {
    std::uint64_t n = 0;
    const auto rects = nodeRects();
    for (std::size_t k = 0; k < m_nodes.size(); ++k) {
        const Node& node = m_nodes[k];
        std::uint64_t terminals = 0;
        for (std::uint32_t e = node.entryBegin; e < node.entryBegin + node.entryCount; ++e)
            terminals += m_entryMaterial[e] != kStar;
        n += terminals * rects[k].width * rects[k].height;
    }
    return n;
}

std::uint64_t QuadStack::terminalEntryCount() const {
    return std::uint64_t(
        std::count_if(m_entryMaterial.begin(), m_entryMaterial.end(),
                      [](MaterialId m) { return m != kStar; }));
}

float QuadStack::maxTop() const {
    float best = 0.0f;
    std::vector<float> values;
    for (std::uint32_t h = 0; h < m_heightfields.size(); ++h) {
        values.resize(std::size_t(m_heightfields.width(h)) * m_heightfields.height(h));
        m_heightfields.decode(h, values);
        for (float v : values) best = std::max(best, v);
    }
    return best;
}

QuadStackMemory QuadStack::memoryUsage() const {
    QuadStackMemory m;
    m.treeBytes = m_nodes.size() * sizeof(Node);
    m.attributeBytes = m_entryMaterial.size() * sizeof(MaterialId) +
                       m_entryHeightfield.size() * sizeof(std::uint32_t) +
                       m_heightfieldOwner.size() * sizeof(std::uint32_t) +
                       m_heightfieldOrigin.size() * sizeof(m_heightfieldOrigin[0]);
    m.heightfields = m_heightfields.bytes();
    m.flagBytes = m_cellFlags.size();
    return m;
}

void QuadStack::validate() const {
    auto fail = [](const std::string& what) { throw ValueError("QuadStack: " + what); };
    if (m_nodes.empty()) {
        if (m_grid.cellCount() != 0) fail("no tree for a grid of " +
                                          std::to_string(m_grid.cellCount()) + " cells");
        return;
    }
    if (m_entryMaterial.size() != m_entryHeightfield.size())
        fail("entry materials and heightfields differ in number");
    if (m_heightfieldOwner.size() != m_heightfields.size())
        fail(std::to_string(m_heightfieldOwner.size()) + " heightfield owners for " +
             std::to_string(m_heightfields.size()) + " heightfields");
    const auto rects = nodeRects();
    std::vector<std::uint32_t> parent(m_nodes.size(), UINT32_MAX);
    for (std::uint32_t n = 0; n < m_nodes.size(); ++n) {
        const Node& r = m_nodes[n];
        const std::string at = "node " + std::to_string(n) + ": ";
        if (n > 0 && parent[n] == UINT32_MAX) fail(at + "not the child of any node");
        if (std::uint64_t(r.entryBegin) + r.entryCount > m_entryMaterial.size())
            fail(at + "entries beyond the entry table");
        if (!r.isLeaf()) {
            const std::uint32_t count = rects[n].childCount();
            if (count == 0) fail(at + "a single cell with children");
            // Children come after their parent: the tree has no cycles and every descent ends.
            if (r.firstChild <= n || std::uint64_t(r.firstChild) + count > m_nodes.size())
                fail(at + "children out of order or beyond the node table");
            for (std::uint32_t c = 0; c < count; ++c) {
                if (parent[r.firstChild + c] != UINT32_MAX) fail(at + "shares a child");
                parent[r.firstChild + c] = n;
            }
        }
        for (std::uint32_t e = r.entryBegin; e < r.entryBegin + r.entryCount; ++e) {
            const std::string ea = at + "entry " + std::to_string(e - r.entryBegin) + ": ";
            const MaterialId m = m_entryMaterial[e];
            if (m == kStar ? r.isLeaf() : !m_materials.contains(m))
                fail(ea + (m == kStar ? std::string("*-interval in a leaf")
                                      : "material id " + std::to_string(m) + " not in the table"));
            const std::uint32_t hf = m_entryHeightfield[e];
            if (hf >= m_heightfields.size()) fail(ea + "heightfield beyond the pool");
            // The owner must be this node or an ancestor (its rectangle contains this one).
            std::uint32_t o = m_heightfieldOwner[hf], a = n;
            while (a != o && a != 0) a = parent[a];
            if (a != o) fail(ea + "heightfield owned by a node that is not an ancestor");
        }
    }
    for (std::uint32_t h = 0; h < m_heightfields.size(); ++h) {
        const std::uint32_t o = m_heightfieldOwner[h];
        if (o >= m_nodes.size()) fail("heightfield " + std::to_string(h) + ": owner beyond the tree");
        if (m_heightfields.width(h) != rects[o].width || m_heightfields.height(h) != rects[o].height)
            fail("heightfield " + std::to_string(h) + ": size differs from its node's rectangle");
    }
    if (!m_cellFlags.empty() && m_cellFlags.size() != cellCount())
        fail("cell flags for " + std::to_string(m_cellFlags.size()) + " cells");
}

} // namespace strata::quadstack
