// The standard encoding: CIS 1.1 elements only. One cis:Partition per non-empty stack, holding
// a cis:GeneralGridCoverage on a 1 x 1 x K grid: the cell centre on regular x/y axes and the
// absolute heights of the tops on a cis:IrregularAxis; the materials (and properties) are its
// range set.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlWrite.hpp"
#include "io/gml/NumberText.hpp"
#include "strata/util/Error.hpp"

#include <cmath>

namespace strata::io::gml {

namespace {
/// Most neighbouring doubles tried when the plain sum does not read back as the same top.
constexpr int kHeightSearchSteps = 64;

/// An absolute height (metres above the datum) from which relativeTop() gives back `top`
/// exactly; throws ValueError when none exists (|z_base| far larger than the top).
double absoluteHeight(double zBase, float top, std::uint64_t cell, std::size_t k) {
    const double first = zBase + double(top);
    if (relativeTop(first, zBase) == top)
        return first;
    double up = first, down = first;
    for (int step = 0; step < kHeightSearchSteps; ++step) {
        up = std::nextafter(up, INFINITY);
        down = std::nextafter(down, -INFINITY);
        if (relativeTop(up, zBase) == top)
            return up;
        if (relativeTop(down, zBase) == top)
            return down;
    }
    throw ValueError("cannot write the standard GML encoding: the top " + numberText(double(top)) +
                     " m of interval " + std::to_string(k) + " of cell " + std::to_string(cell) +
                     " has no absolute height that reads back exactly with z_base " +
                     numberText(zBase) + " m; use the compact encoding");
}

void writeHeights(WriteContext& ctx, int a, std::uint64_t cell, const StackView& s) {
    XmlOut& out = ctx.out;
    out.start("cis:IrregularAxis");
    out.attr("axisLabel", ctx.crs.labels[a]);
    out.attr("uomLabel", ctx.crs.uoms[a]);
    for (std::size_t k = 0; k < s.size(); ++k)
        out.element("cis:C", numberText(absoluteHeight(ctx.grid.zBase(), s.top[k], cell, k)));
    out.end();
}

void writeValues(WriteContext& ctx, std::uint64_t begin, std::uint64_t end) {
    XmlOut& out = ctx.out;
    const auto& props = ctx.grid.properties();
    const auto material = ctx.grid.materialIds();
    std::string text;
    out.start("cis:RangeSet");
    out.start("cis:DataBlock");
    for (std::uint64_t k = begin; k < end; ++k) {
        if (props.empty()) {
            out.element("cis:V", numberText(std::uint64_t(material[k])));
            continue;
        }
        out.start("cis:CV");
        out.element("cis:V", numberText(std::uint64_t(material[k])));
        for (const auto& p : props) {
            text.clear();
            appendNumber(text, p.values[k]);
            out.element("cis:V", text);
        }
        out.end();
    }
    out.end();
    out.end();
}

void writeStack(WriteContext& ctx, std::uint64_t cell) {
    const StackView s = ctx.grid.stack(cell);
    const CellIndex c = ctx.grid.grid().cellIndex(cell);
    const CellBlock block{c.i, c.j, 1, 1};
    XmlOut& out = ctx.out;
    out.start("cis:Partition");
    writeEnvelope(ctx, block, double(s.top.back()));
    out.start("cis:GeneralGridCoverage");
    out.attr("gml:id", "s" + std::to_string(c.i) + "_" + std::to_string(c.j));
    writeCoverageFunction(ctx, block);
    out.start("cis:DomainSet");
    out.start("cis:GeneralGrid");
    out.attr("srsName", ctx.crs.uri);
    out.attr("axisLabels", ctx.crs.labelList());
    writeHorizontalAxes(ctx, block, [&](int a) { writeHeights(ctx, a, cell, s); });
    writeGridLimits(ctx, block, s.size());
    out.end();
    out.end();
    const std::uint64_t begin = ctx.grid.offsets()[cell];
    writeValues(ctx, begin, begin + s.size());
    writeRangeTypeReference(ctx);
    out.end();
    out.end();
    ctx.advance(s.size());
}
} // namespace

void writeStandardPartitions(WriteContext& ctx) {
    ctx.out.start("cis:PartitionSet");
    for (std::uint64_t cell = 0; cell < ctx.grid.cellCount(); ++cell)
        if (ctx.grid.stack(cell).size() > 0)
            writeStack(ctx, cell);
    ctx.out.end();
}

} // namespace strata::io::gml
