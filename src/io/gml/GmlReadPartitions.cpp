// Partitions: cis:Partition elements holding either a standard stack (cis:GeneralGridCoverage
// on a 1 x 1 x K grid) or a compact tile (sbrt:StackTile with sbrt:Stacks).

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlRead.hpp"
#include "io/gml/NumberText.hpp"

#include <cmath>

namespace strata::io::gml {

namespace {
/// What a partition's cis:GeneralGrid said.
struct SubGrid {
    PartitionRecord record;
    std::vector<double> heights; ///< standard: absolute heights of the tops
    bool stackAxis = false;      ///< compact: sbrt:StackAxis instead of cis:IrregularAxis
};

void readRegularAxis(XmlIn& in, const AxisLayout& axes, int a, SubGrid& g) {
    const int d = axes.roles[a] == AxisRole::X ? 0 : 1;
    g.record.centre[d] = doubleAttr(in, "lowerBound");
    g.record.step[d] = doubleAttr(in, "resolution");
    const double upper = doubleAttr(in, "upperBound");
    if (!(g.record.step[d] > 0.0) || upper < g.record.centre[d])
        in.fail("cis:RegularAxis needs resolution > 0 and upperBound >= lowerBound");
    in.skip();
}

void readVerticalAxis(XmlIn& in, ReadDoc& doc, SubGrid& g) {
    if (in.is(kNsSbrt, "StackAxis")) {
        g.stackAxis = true;
        const double base = doubleAttr(in, "base");
        if (doc.tileBase && *doc.tileBase != base)
            in.fail("sbrt:StackAxis base " + numberText(base) + " differs from the base " +
                    numberText(*doc.tileBase) + " of an earlier tile");
        if (!doc.tileBase)
            doc.tileBaseWhere = in.here();
        doc.tileBase = base;
        in.skip();
        return;
    }
    if (!in.is(kNsCis, "IrregularAxis"))
        in.fail("expected the vertical cis:IrregularAxis");
    if (in.isEmpty())
        in.fail("cis:IrregularAxis lists no heights");
    while (nextChild(in)) {
        if (!in.is(kNsCis, "C"))
            in.fail("expected cis:C heights");
        const std::string& text = in.readText();
        TokenCursor t(text);
        std::string_view token;
        double h = 0.0;
        if (!t.next(token) || !parseNumber(token, h) || !std::isfinite(h))
            in.fail("height '" + text + "' is not a finite number");
        g.heights.push_back(h);
    }
}

void readGridLimits(XmlIn& in, const AxisLayout& axes, SubGrid& g) {
    int a = 0;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (!in.is(kNsCis, "IndexAxis") || a >= 3)
                in.fail("expected three cis:IndexAxis");
            const std::uint64_t lo = integerAttr(in, "lowerBound");
            const std::uint64_t hi = integerAttr(in, "upperBound");
            if (hi < lo || hi >= UINT32_MAX)
                in.fail("index bounds out of order or too large");
            if (axes.roles[a] == AxisRole::X) {
                g.record.block.i0 = std::uint32_t(lo);
                g.record.block.ni = std::uint32_t(hi - lo + 1);
            } else if (axes.roles[a] == AxisRole::Y) {
                g.record.block.j0 = std::uint32_t(lo);
                g.record.block.nj = std::uint32_t(hi - lo + 1);
            }
            ++a;
            in.skip();
        }
    if (a != 3)
        in.fail("cis:GridLimits needs three cis:IndexAxis (i j k)");
}

SubGrid readGeneralGrid(XmlIn& in, ReadDoc& doc) {
    const AxisLayout& axes = *doc.axes;
    SubGrid g;
    if (in.requireAttr("srsName") != axes.srsName)
        in.fail("srsName differs from the coverage's '" + axes.srsName + "'");
    const auto labels = splitList(in.requireAttr("axisLabels"));
    if (labels.size() != 3 || labels[0] != axes.labels[0] || labels[1] != axes.labels[1] ||
        labels[2] != axes.labels[2])
        in.fail("axisLabels differ from the coverage's '" + axes.labels[0] + " " + axes.labels[1] +
                " " + axes.labels[2] + "'");
    int a = 0;
    bool limits = false;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (in.is(kNsCis, "GridLimits")) {
                readGridLimits(in, axes, g);
                limits = true;
                continue;
            }
            if (a >= 3)
                in.fail("more than three axes in a 3-D grid");
            if (in.requireAttr("axisLabel") != axes.labels[a])
                in.fail("axis label '" + *in.attr("axisLabel") + "' where the axisLabels say '" +
                        axes.labels[a] + "'");
            if (axes.roles[a] == AxisRole::Height)
                readVerticalAxis(in, doc, g);
            else if (in.is(kNsCis, "RegularAxis"))
                readRegularAxis(in, axes, a, g);
            else
                in.fail("expected a cis:RegularAxis for the horizontal axis " + axes.labels[a]);
            ++a;
        }
    if (a != 3 || !limits)
        in.fail("a partition grid needs its three axes and cis:GridLimits (cell indices)");
    return g;
}

/// Read one value of a standard stack's range set.
float valueOf(XmlIn& in, const char* what) {
    const std::string& text = in.readText();
    TokenCursor t(text);
    std::string_view token;
    float v = 0.0f;
    if (!t.next(token) || !parseNumber(token, v))
        in.fail(std::string(what) + " '" + text + "' is not a number");
    return v;
}

MaterialId materialOf(XmlIn& in, ReadDoc& doc) {
    const std::string& text = in.readText();
    TokenCursor t(text);
    std::string_view token;
    std::uint64_t id = 0;
    if (!t.next(token) || !parseNumber(token, id) || id > 65535)
        in.fail("material '" + text + "' is not a material id (0-65535)");
    doc.noteMaterial(MaterialId(id), in, -1);
    return MaterialId(id);
}

/// Fix the number of properties per interval at the first partition; later ones must agree.
void setPropertyFields(XmlIn& in, ReadDoc& doc, std::vector<std::string> names) {
    if (!doc.propertyFields) {
        doc.properties.resize(names.size());
        doc.propertyFields = std::move(names);
        doc.fieldsWhere = in.here();
        return;
    }
    auto& known = *doc.propertyFields;
    bool same = known.size() == names.size();
    for (std::size_t p = 0; same && p < names.size(); ++p)
        same = known[p].empty() || names[p].empty() || known[p] == names[p];
    if (!same)
        in.fail(std::to_string(names.size()) + " property values per interval where earlier " +
                "partitions have " + std::to_string(known.size()));
}

void readCompositeValue(XmlIn& in, ReadDoc& doc) {
    std::vector<float> values;
    std::optional<MaterialId> material;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (!in.is(kNsCis, "V"))
                in.fail("expected cis:V inside cis:CV");
            if (!material)
                material = materialOf(in, doc);
            else
                values.push_back(valueOf(in, "property value"));
        }
    if (!material)
        in.fail("an empty cis:CV; expected the material and the properties");
    setPropertyFields(in, doc, std::vector<std::string>(values.size()));
    doc.material.push_back(*material);
    for (std::size_t p = 0; p < values.size(); ++p)
        doc.properties[p].push_back(values[p]);
}

/// The range set of a standard stack: one cis:V (material) or cis:CV (material, properties)
/// per level; returns the number of levels.
std::size_t readStackValues(XmlIn& in, ReadDoc& doc) {
    if (in.isEmpty() || !nextChild(in) || !in.is(kNsCis, "DataBlock") || in.isEmpty())
        in.fail("expected a cis:DataBlock with the materials");
    std::size_t count = 0;
    while (nextChild(in)) {
        ++count;
        if (in.is(kNsCis, "CV")) {
            readCompositeValue(in, doc);
            continue;
        }
        if (!in.is(kNsCis, "V"))
            in.fail("expected cis:V or cis:CV values");
        setPropertyFields(in, doc, {});
        doc.material.push_back(materialOf(in, doc));
    }
    while (nextChild(in))
        in.skip(); // nothing else belongs in a cis:RangeSet
    return count;
}

void appendHeights(XmlIn& in, ReadDoc& doc, const std::vector<double>& heights) {
    float previous = 0.0f;
    for (std::size_t k = 0; k < heights.size(); ++k) {
        const float top = relativeTop(heights[k], doc.axes->baseM);
        if (!std::isfinite(top))
            in.fail("height " + numberText(heights[k]) + " of level " + std::to_string(k) +
                    " is not a finite number of metres above the base as a float");
        if (!(top > previous))
            in.fail("height " + numberText(heights[k]) + " of level " + std::to_string(k) +
                    " is not above the one below (tops must strictly increase from the base " +
                    numberText(doc.axes->baseM) + ")");
        doc.tops.push_back(top);
        previous = top;
    }
}

/// A standard stack: cis:GeneralGridCoverage on a 1 x 1 x K grid.
void readStack(XmlIn& in, ReadDoc& doc, PartitionRecord& record) {
    std::optional<SubGrid> grid;
    std::size_t values = 0;
    bool haveValues = false;
    const std::uint64_t firstInterval = doc.material.size();
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (in.is(kNsCis, "DomainSet")) {
                if (in.isEmpty() || !nextChild(in) || !in.is(kNsCis, "GeneralGrid"))
                    in.fail("expected a cis:GeneralGrid");
                grid = readGeneralGrid(in, doc);
                while (nextChild(in))
                    in.skip();
            } else if (in.is(kNsCis, "RangeSet")) {
                if (!grid)
                    in.fail("cis:RangeSet before cis:DomainSet");
                values = readStackValues(in, doc);
                haveValues = true;
                if (values != grid->heights.size())
                    in.fail(std::to_string(values) + " values for " +
                            std::to_string(grid->heights.size()) + " heights of the stack; " +
                            "expected one value per height");
            } else {
                in.skip();
            }
        }
    if (!grid || !haveValues || grid->stackAxis)
        in.fail("a stack coverage needs a cis:DomainSet with a cis:IrregularAxis and a "
                "cis:RangeSet");
    if (grid->record.block.ni != 1 || grid->record.block.nj != 1)
        in.fail("a stack coverage must cover exactly one cell (its cis:GridLimits cover " +
                std::to_string(grid->record.block.ni) + " x " +
                std::to_string(grid->record.block.nj) + ")");
    appendHeights(in, doc, grid->heights);
    doc.anyAbsolute = true;
    const auto line = record.line;
    record = grid->record;
    record.line = line;
    record.firstInterval = firstInterval;
    record.firstStack = doc.stackSizes.size();
    doc.stackSizes.push_back(std::uint32_t(values));
}

/// Parse the tuples of one s or c element into the collected arrays.
void readTuples(XmlIn& in, ReadDoc& doc, const std::string& text, float& previousTop,
                std::uint64_t& stackSize) {
    const std::size_t width = 2 + doc.propertyFields->size();
    TokenCursor tokens(text);
    std::size_t n = 0;
    for (std::string_view token; tokens.next(token); ++n) {
        const long at = long(tokens.offset() - token.size());
        const std::size_t field = n % width;
        if (field == 0) {
            std::uint64_t id = 0;
            if (!parseNumber(token, id) || id > 65535)
                in.fail("material '" + std::string(token) + "' is not a material id (0-65535)", at);
            doc.noteMaterial(MaterialId(id), in, at);
            doc.material.push_back(MaterialId(id));
            ++stackSize;
        } else if (field == 1) {
            float top = 0.0f;
            if (!parseNumber(token, top) || !std::isfinite(top))
                in.fail("top '" + std::string(token) + "' is not a finite number", at);
            if (!(top > previousTop))
                in.fail("top " + std::string(token) + " m is not above the interval below (" +
                            numberText(double(previousTop)) + " m); tops must strictly increase",
                        at);
            doc.tops.push_back(top);
            previousTop = top;
        } else {
            float v = 0.0f;
            if (!parseNumber(token, v))
                in.fail("property value '" + std::string(token) + "' is not a number", at);
            doc.properties[field - 2].push_back(v);
        }
    }
    if (n % width != 0)
        in.fail(std::to_string(n) + " values, not a whole number of (" + std::to_string(width) +
                "-value) intervals");
    if (stackSize > UINT32_MAX)
        in.fail("a stack of more than 4294967295 intervals");
}

void readStacks(XmlIn& in, ReadDoc& doc, const PartitionRecord& record) {
    auto fields = splitList(in.requireAttr("fields"));
    if (fields.size() < 2 || fields[0] != kMaterialField || fields[1] != kTopField)
        in.fail("fields must start with 'material top'");
    setPropertyFields(in, doc, std::vector<std::string>(fields.begin() + 2, fields.end()));
    const std::uint64_t cells = std::uint64_t(record.block.ni) * record.block.nj;
    std::uint64_t stacks = 0, stackSize = 0;
    float previousTop = 0.0f;
    if (!in.isEmpty())
        while (nextChild(in)) {
            const bool isStart = in.is(kNsSbrt, "s");
            if (!isStart && !in.is(kNsSbrt, "c"))
                in.fail("expected s or c elements");
            if (isStart) {
                if (stacks == cells)
                    in.fail("more stacks than the " + std::to_string(cells) + " cells of the tile");
                if (stacks)
                    doc.stackSizes.back() = std::uint32_t(stackSize);
                doc.stackSizes.push_back(0);
                ++stacks;
                stackSize = 0;
                previousTop = 0.0f;
            } else if (stacks == 0) {
                in.fail("a c element continues a stack, but no s element came before it");
            }
            readTuples(in, doc, in.readText(), previousTop, stackSize);
        }
    if (stacks)
        doc.stackSizes.back() = std::uint32_t(stackSize);
    if (stacks != cells)
        in.fail(std::to_string(stacks) + " stacks for the " + std::to_string(cells) +
                " cells of the tile (cis:GridLimits); expected one s element per cell");
}

/// A compact tile: sbrt:StackTile.
void readTile(XmlIn& in, ReadDoc& doc, PartitionRecord& record) {
    std::optional<SubGrid> grid;
    bool haveStacks = false;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (in.is(kNsCis, "DomainSet")) {
                if (in.isEmpty() || !nextChild(in) || !in.is(kNsCis, "GeneralGrid"))
                    in.fail("expected a cis:GeneralGrid");
                grid = readGeneralGrid(in, doc);
                if (!grid->stackAxis)
                    in.fail("a tile's vertical axis must be an sbrt:StackAxis");
                while (nextChild(in))
                    in.skip();
                const auto line = record.line;
                record = grid->record;
                record.line = line;
                record.firstInterval = doc.material.size();
                record.firstStack = doc.stackSizes.size();
            } else if (in.is(kNsSbrt, "Stacks")) {
                if (!grid)
                    in.fail("sbrt:Stacks before the tile's cis:DomainSet");
                readStacks(in, doc, record);
                haveStacks = true;
            } else {
                in.skip();
            }
        }
    if (!grid || !haveStacks)
        in.fail("a tile needs a cis:DomainSet and sbrt:Stacks");
}

void readPartition(XmlIn& in, ReadDoc& doc) {
    PartitionRecord record;
    record.line = in.here().line;
    bool haveCoverage = false;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (in.is(kNsCis, "GeneralGridCoverage")) {
                readStack(in, doc, record);
                haveCoverage = true;
            } else if (in.is(kNsSbrt, "StackTile")) {
                readTile(in, doc, record);
                haveCoverage = true;
            } else if (in.is(kNsCis, "CoverageRef") || in.is(kNsCis, "CoverageId")) {
                in.fail("the partition refers to a coverage elsewhere; SBRT-GML partitions hold "
                        "their stacks inline");
            } else {
                in.skip(); // cis:Envelope: the cells come from cis:GridLimits
            }
        }
    if (!haveCoverage)
        in.fail("the partition holds no stack or tile coverage");
    doc.partitions.push_back(record);
}
} // namespace

void readPartitionSet(XmlIn& in, ReadDoc& doc) {
    if (in.isEmpty())
        return;
    while (nextChild(in)) {
        if (!in.is(kNsCis, "Partition"))
            in.fail("expected cis:Partition (position-value partitions are not SBRT-GML)");
        readPartition(in, doc);
        if (doc.partitions.size() % 64 == 0)
            reportProgress(doc.progress, "reading GML", in.fractionRead());
    }
}

} // namespace strata::io::gml
