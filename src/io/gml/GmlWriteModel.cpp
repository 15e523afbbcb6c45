// sbrt:StackModel: what a reader needs beyond CIS to rebuild the model bit for bit.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlWrite.hpp"
#include "io/gml/NumberText.hpp"

#include <cstdio>

namespace strata::io::gml {

namespace {
std::string colourText(const Rgb& c) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02X%02X%02X", c.r, c.g, c.b);
    return buffer;
}

/// Ids of the materials to write: those intervals use (or all), in id order.
std::vector<bool> materialsToWrite(const StackGrid& grid, bool keepAll) {
    std::vector<bool> used(grid.materials().size(), keepAll);
    if (!keepAll)
        for (MaterialId id : grid.materialIds())
            used[id] = true;
    return used;
}

void writeGridElement(WriteContext& ctx) {
    const Grid2D& g = ctx.grid.grid();
    ctx.out.start("sbrt:Grid");
    if (!g.srs.empty())
        ctx.out.attr("srs", g.srs);
    ctx.out.attr("x0", numberText(g.x0));
    ctx.out.attr("y0", numberText(g.y0));
    ctx.out.attr("dx", numberText(g.dx));
    ctx.out.attr("dy", numberText(g.dy));
    ctx.out.attr("nx", numberText(std::uint64_t(g.nx)));
    ctx.out.attr("ny", numberText(std::uint64_t(g.ny)));
    ctx.out.end();
}

void writeMaterialTable(WriteContext& ctx) {
    const auto& entries = ctx.grid.materials().entries();
    const auto selected = materialsToWrite(ctx.grid, ctx.options.keepAllMaterials);
    ctx.out.start("sbrt:MaterialTable");
    ctx.out.attr("gml:id", kMaterialsId);
    for (std::size_t id = 0; id < entries.size(); ++id) {
        if (!selected[id])
            continue;
        const Material& m = entries[id];
        ctx.out.start("sbrt:Material");
        ctx.out.attr("gml:id", "material-" + std::to_string(id));
        ctx.out.attr("id", std::to_string(id));
        ctx.out.attr("name", m.name);
        ctx.out.attr("code", m.code);
        if (m.colour)
            ctx.out.attr("colour", colourText(*m.colour));
        ctx.out.end();
    }
    ctx.out.end();
}

void writeCellFlags(WriteContext& ctx) {
    const auto flags = ctx.grid.cellFlags();
    std::string pairs;
    std::size_t count = 0;
    auto flush = [&] {
        if (count == 0)
            return;
        ctx.out.element("sbrt:CellFlags", pairs);
        pairs.clear();
        count = 0;
    };
    for (std::size_t c = 0; c < flags.size(); ++c) {
        if (flags[c] == 0)
            continue;
        if (count)
            pairs += ' ';
        appendNumber(pairs, std::uint64_t(c));
        pairs += ' ';
        appendNumber(pairs, std::uint64_t(flags[c]));
        if (++count == kMaxFlagPairsPerElement)
            flush();
    }
    flush();
}
} // namespace

void writeStackModel(WriteContext& ctx) {
    XmlOut& out = ctx.out;
    out.start("sbrt:StackModel");
    out.attr("gml:id", kModelId);
    out.attr("zBase", numberText(ctx.grid.zBase()));
    out.attr("intervals", numberText(ctx.grid.intervalCount()));
    if (!ctx.grid.cellFlags().empty())
        out.attr("hasCellFlags", "true");
    writeGridElement(ctx);
    writeMaterialTable(ctx);
    const auto& props = ctx.grid.properties();
    for (std::size_t p = 0; p < props.size(); ++p) {
        out.start("sbrt:IntervalProperty");
        out.attr("name", props[p].name);
        out.attr("field", ctx.fields[p]);
        out.attr("uom", props[p].unit);
        out.end();
    }
    writeCellFlags(ctx);
    if (const auto& v = ctx.grid.voxelSource()) {
        out.start("sbrt:VoxelSource");
        out.attr("dz", numberText(v->dz));
        out.attr("nz", numberText(std::uint64_t(v->nz)));
        out.attr("type", voxelTypeName(v->type));
        if (v->nodata)
            out.attr("nodata", std::to_string(*v->nodata));
        out.end();
    }
    out.end();
}

} // namespace strata::io::gml
