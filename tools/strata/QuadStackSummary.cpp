#include "QuadStackSummary.hpp"

#include "strata/quadstack/RayBounds.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace strata::cli {

nlohmann::ordered_json quadStackSummary(const quadstack::QuadStack& qs) {
    using nlohmann::ordered_json;
    std::uint64_t leaves = 0, routing = 0;
    std::uint32_t depth = 0;
    std::vector<std::uint32_t> level(qs.nodes().size(), 0);
    const auto rects = qs.nodeRects();
    for (std::size_t n = 0; n < qs.nodes().size(); ++n) {
        const auto& node = qs.nodes()[n];
        depth = std::max(depth, level[n] + 1);
        leaves += node.isLeaf();
        routing += !node.isLeaf() && node.entryCount == 0;
        if (node.isLeaf()) continue;
        for (std::uint32_t c = 0; c < rects[n].childCount(); ++c)
            level[node.firstChild + c] = level[n] + 1;
    }
    auto mem = qs.memoryUsage();
    // The bounds direct rendering builds (thesis 7.3: min-max mipmaps) are counted as in
    // table 7.7, though a QuadStack that is only sampled never carries them; their size
    // follows from the tree, so the heightfields are not decoded for it.
    mem.mipmapBytes = quadstack::rayBoundsBytes(qs);
    const std::uint64_t total = mem.totalBytes();
    auto part = [total](std::uint64_t bytes) {
        return ordered_json{{"bytes", bytes},
                            {"percent", total ? 100.0 * double(bytes) / double(total) : 0.0}};
    };
    ordered_json j;
    j["nodes"] = qs.nodes().size();
    j["leaves"] = leaves;
    j["routing_nodes"] = routing;
    j["depth"] = depth;
    j["entries"] = qs.entryMaterials().size();
    j["terminal_entries"] = qs.terminalEntryCount();
    j["star_entries"] = qs.entryMaterials().size() - qs.terminalEntryCount();
    j["heightfields"] = qs.heightfields().size();
    j["height_step_m"] = qs.heightfields().step();
    j["block_size"] = qs.heightfields().blockSize();
    j["tree_and_attributes"] = part(mem.treeBytes + mem.attributeBytes);
    j["heightfields_bytes"] = part(mem.heightfields.total());
    j["heightfield_parts"] = {{"header_bytes", mem.heightfields.headerBytes},
                              {"descriptor_bytes", mem.heightfields.descriptorBytes},
                              {"data_bytes", mem.heightfields.dataBytes}};
    j["mipmaps"] = part(mem.mipmapBytes);
    j["flag_bytes"] = mem.flagBytes;
    // What sampling and storage need; table 7.7's total adds the rendering bounds.
    j["total_bytes"] = total - mem.mipmapBytes;
    j["total_with_mipmaps_bytes"] = total;
    return j;
}

nlohmann::ordered_json bitsPerVoxel(std::uint64_t bytes, std::uint64_t cells,
                                    const std::optional<VoxelSource>& source) {
    if (!source || cells * source->nz == 0) return nullptr;
    return 8.0 * double(bytes) / double(cells * source->nz);
}

void printQuadStackSummary(const nlohmann::ordered_json& q, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "quadstack:   %llu nodes (%llu leaves, depth %u), %llu entries (%llu "
                  "terminal, %llu *-intervals), %llu heightfields\n",
                  (unsigned long long)q["nodes"].get<std::uint64_t>(),
                  (unsigned long long)q["leaves"].get<std::uint64_t>(),
                  q["depth"].get<unsigned>(),
                  (unsigned long long)q["entries"].get<std::uint64_t>(),
                  (unsigned long long)q["terminal_entries"].get<std::uint64_t>(),
                  (unsigned long long)q["star_entries"].get<std::uint64_t>(),
                  (unsigned long long)q["heightfields"].get<std::uint64_t>());
    out << line;
    const double step = q["height_step_m"].get<double>();
    if (step > 0)
        std::snprintf(line, sizeof line, "heights:     on a %g m grid, blocks of %u x %u\n", step,
                      q["block_size"].get<unsigned>(), q["block_size"].get<unsigned>());
    else
        std::snprintf(line, sizeof line, "heights:     float bits (no common grid), blocks of "
                      "%u x %u\n", q["block_size"].get<unsigned>(), q["block_size"].get<unsigned>());
    out << line;
    auto row = [&](const char* name, const nlohmann::ordered_json& p) {
        std::snprintf(line, sizeof line, "  %-22s %14llu bytes  %5.1f %%\n", name,
                      (unsigned long long)p["bytes"].get<std::uint64_t>(),
                      p["percent"].get<double>());
        out << line;
    };
    out << "memory breakdown (thesis table 7.7):\n";
    row("tree + attributes", q["tree_and_attributes"]);
    row("heightfields", q["heightfields_bytes"]);
    row("min-max mipmaps", q["mipmaps"]);
    out << "  (the mipmaps: per-cell tops, per-entry height bounds and effective gstacks, built "
           "only when rendering the QuadStack directly)\n";
}

} // namespace strata::cli
