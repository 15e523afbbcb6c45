// The size of a QuadStack's ray bounds from its tree alone (see RayBounds.hpp): reports need
// the byte count, and building the bounds decodes every heightfield.

#include "strata/quadstack/RayBounds.hpp"

#include <vector>

namespace strata::quadstack {

std::uint64_t rayBoundsBytes(const QuadStack& qs) {
    const auto nodes = qs.nodes();
    const auto mats = qs.entryMaterials();
    const auto terminalOwn = [&](const Node& n) {
        std::uint64_t t = 0;
        for (std::uint32_t e = n.entryBegin; e < n.entryBegin + n.entryCount; ++e)
            t += mats[e] != kStar;
        return t;
    };
    // Per node: the length of its effective gstack and how many of those are terminal (the
    // part a child with entries of its own keeps), computed top-down as effectiveGstack
    // merges them; the merge orders the entries by height but never drops or adds one.
    std::vector<std::uint64_t> size(nodes.size(), 0), terminal(nodes.size(), 0);
    if (!nodes.empty()) {
        size[0] = nodes[0].entryCount;
        terminal[0] = terminalOwn(nodes[0]);
    }
    const auto rects = qs.nodeRects();
    std::uint64_t kept = 0; // entries of the lists RayBounds stores: internal nodes and the root
    for (std::uint32_t n = 0; n < nodes.size(); ++n) {
        if (nodes[n].isLeaf()) {
            if (n == 0) kept += size[0];
            continue;
        }
        kept += size[n];
        for (std::uint32_t c = 0; c < rects[n].childCount(); ++c) {
            const std::uint32_t child = nodes[n].firstChild + c;
            const Node& cn = nodes[child];
            if (cn.entryCount == 0) {
                size[child] = size[n];
                terminal[child] = terminal[n];
            } else {
                size[child] = terminal[n] + cn.entryCount;
                terminal[child] = terminal[n] + terminalOwn(cn);
            }
        }
    }
    const std::uint64_t entries = mats.size();
    // nodeTop per node, cellTop per cell, entryMin and entryMax per entry, effectiveBegin per
    // node + 1, the kept effective lists: 4 bytes each.
    return 4 * (nodes.size() + qs.cellCount() + 2 * entries + (nodes.size() + 1) + kept);
}

} // namespace strata::quadstack
