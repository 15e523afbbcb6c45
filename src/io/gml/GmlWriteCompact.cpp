// The compact encoding: the grid cut into tiles, one cis:Partition per tile that holds any
// interval, each with an sbrt:StackTile whose sbrt:Stacks lists every cell's intervals as
// "material top [property ...]" tuples, one s element per cell.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlWrite.hpp"
#include "io/gml/NumberText.hpp"

#include <algorithm>

namespace strata::io::gml {

namespace {
/// Intervals, highest top and largest stack of a block.
struct BlockStats {
    std::uint64_t intervals = 0;
    std::uint64_t levels = 0;
    float maxTop = 0.0f;
};

BlockStats statsOf(const StackGrid& grid, const CellBlock& b) {
    BlockStats s;
    for (std::uint32_t j = b.j0; j < b.j0 + b.nj; ++j)
        for (std::uint32_t i = b.i0; i < b.i0 + b.ni; ++i) {
            const StackView v = grid.stack(CellIndex{i, j});
            s.intervals += v.size();
            s.levels = std::max<std::uint64_t>(s.levels, v.size());
            if (v.size())
                s.maxTop = std::max(s.maxTop, v.top.back());
        }
    return s;
}

/// Append the tuples of intervals [begin, end) to `text`.
void appendTuples(const StackGrid& grid, std::uint64_t begin, std::uint64_t end,
                  std::string& text) {
    const auto material = grid.materialIds();
    const auto top = grid.tops();
    const auto& props = grid.properties();
    for (std::uint64_t k = begin; k < end; ++k) {
        if (k != begin)
            text += ' ';
        appendNumber(text, std::uint64_t(material[k]));
        text += ' ';
        appendNumber(text, top[k]);
        for (const auto& p : props) {
            text += ' ';
            appendNumber(text, p.values[k]);
        }
    }
}

/// One s element for a stack, then c elements for what does not fit in it.
void appendStack(const StackGrid& grid, std::uint64_t cell, std::string& text) {
    const std::uint64_t begin = grid.offsets()[cell], end = grid.offsets()[cell + 1];
    text += "\n<s>";
    std::uint64_t k = begin;
    do {
        const std::uint64_t stop = std::min<std::uint64_t>(end, k + kMaxIntervalsPerElement);
        if (k != begin)
            text += "<c>";
        appendTuples(grid, k, stop, text);
        text += k == begin ? "</s>" : "</c>";
        k = stop;
    } while (k < end);
}

std::string fieldList(const WriteContext& ctx) {
    std::string list = std::string(kMaterialField) + " " + kTopField;
    for (const auto& f : ctx.fields)
        list += " " + f;
    return list;
}

void writeStacks(WriteContext& ctx, const CellBlock& b, const std::string& id) {
    XmlOut& out = ctx.out;
    out.start("sbrt:Stacks");
    // A default namespace lets every cell's element be a bare "s".
    out.attr("xmlns", kNsSbrt);
    out.attr("gml:id", id);
    out.attr("fields", fieldList(ctx));
    out.indent(false);
    std::string text;
    for (std::uint32_t j = b.j0; j < b.j0 + b.nj; ++j) {
        text.clear();
        for (std::uint32_t i = b.i0; i < b.i0 + b.ni; ++i)
            appendStack(ctx.grid, ctx.grid.grid().cellNumber(CellIndex{i, j}), text);
        out.raw(text);
    }
    out.raw("\n");
    out.end();
    out.raw("\n"); // so the tile's end tag starts its own line
    out.indent(true);
}

void writeTile(WriteContext& ctx, const CellBlock& b, std::uint32_t ti, std::uint32_t tj) {
    const BlockStats stats = statsOf(ctx.grid, b);
    if (stats.intervals == 0)
        return; // nothing to say: its stacks are empty
    const std::string id = "t" + std::to_string(ti) + "_" + std::to_string(tj);
    XmlOut& out = ctx.out;
    out.start("cis:Partition");
    writeEnvelope(ctx, b, double(stats.maxTop));
    out.start("sbrt:StackTile");
    out.attr("gml:id", id);
    writeCoverageFunction(ctx, b);
    out.start("cis:DomainSet");
    out.start("cis:GeneralGrid");
    out.attr("srsName", ctx.crs.uri);
    out.attr("axisLabels", ctx.crs.labelList());
    writeHorizontalAxes(ctx, b, [&](int a) {
        out.start("sbrt:StackAxis");
        out.attr("axisLabel", ctx.crs.labels[a]);
        out.attr("uomLabel", ctx.crs.uoms[a]);
        out.attr("base", numberText(ctx.grid.zBase()));
        out.end();
    });
    writeGridLimits(ctx, b, stats.levels);
    out.end();
    out.end();
    out.start("cis:RangeSet");
    out.element("cis:FileReference", "#" + id + "s");
    out.end();
    writeRangeTypeReference(ctx);
    writeStacks(ctx, b, id + "s");
    out.end();
    out.end();
    ctx.advance(stats.intervals);
}
} // namespace

void writeCompactPartitions(WriteContext& ctx) {
    const Grid2D& g = ctx.grid.grid();
    const std::uint32_t t = ctx.options.tileSize;
    ctx.out.start("cis:PartitionSet");
    for (std::uint32_t j0 = 0, tj = 0; j0 < g.ny; j0 += std::min(t, g.ny - j0), ++tj)
        for (std::uint32_t i0 = 0, ti = 0; i0 < g.nx; i0 += std::min(t, g.nx - i0), ++ti)
            writeTile(ctx, CellBlock{i0, j0, std::min(t, g.nx - i0), std::min(t, g.ny - j0)}, ti,
                      tj);
    ctx.out.end();
}

} // namespace strata::io::gml
