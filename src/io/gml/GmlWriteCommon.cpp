// The parts of an SBRT-GML document both encodings share: coverage function, envelopes, grid
// axes and limits, range type, and the domain of a model without intervals.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlWrite.hpp"
#include "io/gml/NumberText.hpp"

#include <algorithm>

namespace strata::io::gml {

void WriteContext::advance(std::uint64_t intervals) {
    const std::uint64_t total = grid.intervalCount();
    const std::uint64_t step = std::max<std::uint64_t>(total / 100, 1);
    const std::uint64_t before = done / step;
    done += intervals;
    if (done / step != before || done == total)
        reportProgress(options.progress, "writing GML", total ? double(done) / double(total) : 1.0);
}

namespace {
/// The value of a block's lower index along a CRS axis: column, row or interval level.
std::uint64_t lowIndex(const WriteContext& ctx, int a, const CellBlock& b) {
    switch (ctx.crs.roles[a]) {
    case AxisRole::X:
        return b.i0;
    case AxisRole::Y:
        return b.j0;
    case AxisRole::Height:
        break;
    }
    return 0;
}

std::uint64_t highIndex(const WriteContext& ctx, int a, const CellBlock& b, std::uint64_t levels) {
    switch (ctx.crs.roles[a]) {
    case AxisRole::X:
        return b.i0 + b.ni - 1;
    case AxisRole::Y:
        return b.j0 + b.nj - 1;
    case AxisRole::Height:
        break;
    }
    return levels ? levels - 1 : 0;
}

const char* const kIndexLabels[3] = {"i", "j", "k"};
} // namespace

void writeCoverageFunction(WriteContext& ctx, const CellBlock& start) {
    const int h = ctx.crs.axisOf(AxisRole::Height), x = ctx.crs.axisOf(AxisRole::X),
              y = ctx.crs.axisOf(AxisRole::Y);
    // GML 19.3.14: the first axis listed varies fastest.
    std::string order =
        "+" + std::to_string(h + 1) + " +" + std::to_string(x + 1) + " +" + std::to_string(y + 1);
    std::string point;
    for (int a = 0; a < 3; ++a) {
        if (a)
            point += ' ';
        appendNumber(point, lowIndex(ctx, a, start));
    }
    ctx.out.start("cis:CoverageFunction");
    ctx.out.start("gml:GridFunction");
    ctx.out.start("gml:sequenceRule");
    ctx.out.attr("axisOrder", order);
    ctx.out.text("Linear");
    ctx.out.end();
    ctx.out.element("gml:startPoint", point);
    ctx.out.end();
    ctx.out.end();
}

void writeEnvelope(WriteContext& ctx, const CellBlock& b, double topM) {
    const Grid2D& g = ctx.grid.grid();
    XmlOut& out = ctx.out;
    out.start("cis:Envelope");
    out.attr("srsName", ctx.crs.uri);
    out.attr("axisLabels", ctx.crs.labelList());
    out.attr("srsDimension", "3");
    for (int a = 0; a < 3; ++a) {
        double lo = ctx.grid.zBase(), hi = ctx.grid.zBase() + topM;
        if (ctx.crs.roles[a] == AxisRole::X) {
            lo = g.x0 + double(b.i0) * g.dx;
            hi = g.x0 + double(b.i0 + b.ni) * g.dx;
        } else if (ctx.crs.roles[a] == AxisRole::Y) {
            lo = g.y0 + double(b.j0) * g.dy;
            hi = g.y0 + double(b.j0 + b.nj) * g.dy;
        }
        out.start("cis:AxisExtent");
        out.attr("axisLabel", ctx.crs.labels[a]);
        out.attr("uomLabel", ctx.crs.uoms[a]);
        out.attr("lowerBound", numberText(lo));
        out.attr("upperBound", numberText(hi));
        out.end();
    }
    out.end();
}

void writeCoverageHeader(WriteContext& ctx) {
    ctx.out.element("gml:description",
                    "Stack-based representation of terrain (SBRT): each cell of a regular 2D grid "
                    "holds a stack of intervals (material, top); written by Strata.");
    writeCoverageFunction(ctx, CellBlock{});
    const Grid2D& g = ctx.grid.grid();
    writeEnvelope(ctx, CellBlock{0, 0, g.nx, g.ny}, double(ctx.grid.maxTop()));
}

void writeRegularAxis(WriteContext& ctx, int a, const CellBlock& b) {
    const Grid2D& g = ctx.grid.grid();
    const bool isX = ctx.crs.roles[a] == AxisRole::X;
    const std::uint32_t first = isX ? b.i0 : b.j0, count = isX ? b.ni : b.nj;
    const double origin = isX ? g.x0 : g.y0, step = isX ? g.dx : g.dy;
    // Grid points are cell centres: CIS bounds are inclusive point coordinates.
    ctx.out.start("cis:RegularAxis");
    ctx.out.attr("axisLabel", ctx.crs.labels[a]);
    ctx.out.attr("uomLabel", ctx.crs.uoms[a]);
    ctx.out.attr("lowerBound", numberText(origin + (double(first) + 0.5) * step));
    ctx.out.attr("upperBound", numberText(origin + (double(first + count - 1) + 0.5) * step));
    ctx.out.attr("resolution", numberText(step));
    ctx.out.end();
}

void writeGridLimits(WriteContext& ctx, const CellBlock& b, std::uint64_t levels) {
    ctx.out.start("cis:GridLimits");
    ctx.out.attr("srsName", kIndex3dCrs);
    ctx.out.attr("axisLabels", "i j k");
    for (int a = 0; a < 3; ++a) {
        ctx.out.start("cis:IndexAxis");
        ctx.out.attr("axisLabel", kIndexLabels[a]);
        ctx.out.attr("lowerBound", numberText(lowIndex(ctx, a, b)));
        ctx.out.attr("upperBound", numberText(highIndex(ctx, a, b, levels)));
        ctx.out.end();
    }
    ctx.out.end();
}

void writeRangeType(WriteContext& ctx) {
    XmlOut& out = ctx.out;
    out.start("cis:RangeType");
    out.start("swe:DataRecord");
    out.attr("id", kRangeId);
    out.start("swe:field");
    out.attr("name", kMaterialField);
    out.start("swe:Category");
    out.attr("definition", kMaterialDefinition);
    out.element("swe:label", "material");
    out.element("swe:description", "material of the interval: an id of the material table");
    out.start("swe:codeSpace");
    out.attr("xlink:href", std::string("#") + kMaterialsId);
    out.end();
    out.end();
    out.end();
    const auto& props = ctx.grid.properties();
    for (std::size_t p = 0; p < props.size(); ++p) {
        out.start("swe:field");
        out.attr("name", ctx.fields[p]);
        out.start("swe:Quantity");
        out.element("swe:label", props[p].name);
        out.start("swe:uom");
        // UCUM "1" is the unit of a dimensionless quantity; swe:uom codes may not hold
        // spaces or colons (the exact unit text travels in sbrt:IntervalProperty).
        std::string code = props[p].unit.empty() ? "1" : props[p].unit;
        for (char& c : code)
            if (c == ':' || isXmlSpace(c))
                c = '_';
        out.attr("code", code);
        out.end();
        out.end();
        out.end();
    }
    out.end();
    out.end();
}

void writeRangeTypeReference(WriteContext& ctx) {
    ctx.out.start("cis:RangeType");
    ctx.out.element("cis:FileReference", std::string("#") + kRangeId);
    ctx.out.end();
}

void writeEmptyDomain(WriteContext& ctx) {
    const Grid2D& g = ctx.grid.grid();
    XmlOut& out = ctx.out;
    out.start("cis:DomainSet");
    out.start("cis:GeneralGrid");
    out.attr("srsName", ctx.crs.uri);
    out.attr("axisLabels", ctx.crs.labelList());
    const CellBlock all{0, 0, g.nx, g.ny};
    writeHorizontalAxes(ctx, all, [&](int a) {
        // No interval anywhere: one level at z_base.
        out.start("cis:IrregularAxis");
        out.attr("axisLabel", ctx.crs.labels[a]);
        out.attr("uomLabel", ctx.crs.uoms[a]);
        out.element("cis:C", numberText(ctx.grid.zBase()));
        out.end();
    });
    writeGridLimits(ctx, all, 1);
    out.end();
    out.end();
    out.start("cis:RangeSet");
    out.start("cis:DataBlock");
    // Every cell holds the unknown material: the model has no data.
    out.indent(false);
    std::string row;
    for (std::uint32_t i = 0; i < g.nx; ++i)
        row += "<cis:V>0</cis:V>";
    for (std::uint32_t j = 0; j < g.ny; ++j) {
        out.raw("\n");
        out.raw(row);
    }
    out.raw("\n");
    out.end();
    out.indent(true);
    out.end();
}

} // namespace strata::io::gml
