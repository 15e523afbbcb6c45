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
      m_heightfieldOwner(std::move(heightfieldOwner)), m_heightfields(std::move(heightfields)) {}

void QuadStack::setCellFlags(std::vector<std::uint8_t> flags) {
    if (!flags.empty() && flags.size() != cellCount())
        throw ValueError("QuadStack cell flags: " + std::to_string(flags.size()) +
                         " values for " + std::to_string(cellCount()) + " cells");
    m_cellFlags = std::move(flags);
}

std::uint64_t QuadStack::intervalCount() const {
    std::uint64_t n = 0;
    for (const auto& node : m_nodes) {
        std::uint64_t terminals = 0;
        for (std::uint32_t e = node.entryBegin; e < node.entryBegin + node.entryCount; ++e)
            terminals += m_entryMaterial[e] != kStar;
        n += terminals * node.width * node.height;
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
                       m_heightfieldOwner.size() * sizeof(std::uint32_t);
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
    const Node& root = m_nodes[0];
    if (root.x0 != 0 || root.y0 != 0 || root.width != m_grid.nx || root.height != m_grid.ny)
        fail("the root node does not cover the grid");
    if (m_entryMaterial.size() != m_entryHeightfield.size())
        fail("entry materials and heightfields differ in number");
    if (m_heightfieldOwner.size() != m_heightfields.size())
        fail(std::to_string(m_heightfieldOwner.size()) + " heightfield owners for " +
             std::to_string(m_heightfields.size()) + " heightfields");
    std::vector<std::uint32_t> parent(m_nodes.size(), UINT32_MAX);
    for (std::uint32_t n = 0; n < m_nodes.size(); ++n) {
        const Node& r = m_nodes[n];
        const std::string at = "node " + std::to_string(n) + ": ";
        if (r.width == 0 || r.height == 0) fail(at + "empty rectangle");
        if (n > 0 && parent[n] == UINT32_MAX) fail(at + "not the child of any node");
        if (std::uint64_t(r.entryBegin) + r.entryCount > m_entryMaterial.size())
            fail(at + "entries beyond the entry table");
        if (r.childCount == 0) {
            if (r.firstChild != 0) fail(at + "a leaf with a first child");
        } else {
            const std::uint32_t expected = r.width > 1 && r.height > 1 ? 4 : 2;
            if (r.childCount != expected || (r.width == 1 && r.height == 1))
                fail(at + std::to_string(r.childCount) + " children for a " +
                     std::to_string(r.width) + " x " + std::to_string(r.height) + " rectangle");
            // Children come after their parent: the tree has no cycles and every descent ends.
            if (r.firstChild <= n || std::uint64_t(r.firstChild) + r.childCount > m_nodes.size())
                fail(at + "children out of order or beyond the node table");
            const std::uint32_t wl = (r.width + 1) / 2, hl = (r.height + 1) / 2;
            for (std::uint32_t c = 0; c < r.childCount; ++c) {
                const Node& k = m_nodes[r.firstChild + c];
                if (parent[r.firstChild + c] != UINT32_MAX) fail(at + "shares a child");
                parent[r.firstChild + c] = n;
                std::uint32_t x0 = r.x0, y0 = r.y0, w = r.width, h = r.height;
                const bool east = r.childCount == 4 ? (c & 1) : (r.width > 1 && c == 1);
                const bool north = r.childCount == 4 ? (c & 2) : (r.width == 1 && c == 1);
                if (r.width > 1) w = east ? r.width - wl : wl, x0 = east ? r.x0 + wl : r.x0;
                if (r.height > 1 && (r.childCount == 4 || r.width == 1))
                    h = north ? r.height - hl : hl, y0 = north ? r.y0 + hl : r.y0;
                if (k.x0 != x0 || k.y0 != y0 || k.width != w || k.height != h)
                    fail(at + "child " + std::to_string(c) + " does not cover its quadrant");
            }
        }
        for (std::uint32_t e = r.entryBegin; e < r.entryBegin + r.entryCount; ++e) {
            const std::string ea = at + "entry " + std::to_string(e - r.entryBegin) + ": ";
            const MaterialId m = m_entryMaterial[e];
            if (m == kStar ? r.childCount == 0 : !m_materials.contains(m))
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
        if (m_heightfields.width(h) != m_nodes[o].width ||
            m_heightfields.height(h) != m_nodes[o].height)
            fail("heightfield " + std::to_string(h) + ": size differs from its node's rectangle");
    }
    if (!m_cellFlags.empty() && m_cellFlags.size() != cellCount())
        fail("cell flags for " + std::to_string(m_cellFlags.size()) + " cells");
}

} // namespace strata::quadstack
