// Tolerant reader of hand-written SBRT documents in the style of thesis figure 4.7 (once made
// well-formed XML): SBRT:StackBasedTerrain with a RegularGrid of CIS:Axis elements, a
// CIS:Extension materialSet "name code, ...", and CIS:Partition elements whose coverage gives
// a Height axis (lowerBound, upperBound), the interval bottoms as CIS:Displacement
// directPosition and the materials as materialSet. Names are matched by local name, any case,
// any namespace. Bounds of the grid axes are cell edges; the top of a stack is its Height
// upperBound; the lowest Height lowerBound becomes z_base, and a stack starting above it gets
// an unknown interval below its first bottom.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlRead.hpp"
#include "io/gml/NumberText.hpp"
#include "strata/core/StackGridBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace strata::io::gml {

namespace {

/// A regular grid axis: label and cell-edge bounds.
struct ThesisAxis {
    std::string label;
    double lower = 0.0, upper = 0.0, resolution = 1.0;
};

struct ThesisStack {
    std::map<std::string, std::pair<double, double>> extent; // label -> bounds
    double bottom = 0.0, top = 0.0;                          // Height axis bounds
    std::vector<double> bottoms;                             // displacement positions
    std::vector<std::string> codes;                          // materialSet tokens
    XmlLocation where;
};

struct ThesisDoc {
    std::vector<ThesisAxis> axes;
    std::vector<std::pair<std::string, std::string>> materials; // (name, code)
    std::vector<ThesisStack> stacks;
};

double attrNumber(const XmlIn& in, const char* name) {
    // Attributes are looked up by local name without a namespace, as written in the figure.
    return doubleAttr(in, name);
}

std::vector<double> positions(const XmlIn& in, std::string text) {
    std::replace(text.begin(), text.end(), ',', ' ');
    std::vector<double> values;
    for (const auto& t : splitList(text)) {
        double v = 0.0;
        if (!parseNumber(t, v) || !std::isfinite(v))
            in.fail("'" + t + "' is not a height");
        values.push_back(v);
    }
    return values;
}

void parseMaterialSet(const XmlIn& in, const std::string& set, ThesisDoc& doc) {
    std::size_t start = 0;
    while (start <= set.size()) {
        auto end = set.find(',', start);
        if (end == std::string::npos)
            end = set.size();
        auto words = splitList(set.substr(start, end - start));
        if (words.size() >= 2) {
            std::string code = words.back();
            words.pop_back();
            std::string name = words[0];
            for (std::size_t k = 1; k < words.size(); ++k)
                name += " " + words[k];
            doc.materials.emplace_back(name, code);
        } else if (!words.empty()) {
            in.fail("materialSet entry '" + words[0] + "' needs a name and a code");
        }
        start = end + 1;
    }
}

void onStart(XmlIn& in, ThesisDoc& doc, bool inPartition, bool& inGrid) {
    const std::string name = asciiLower(in.local());
    if (name == "regulargrid") {
        inGrid = true;
    } else if (name == "axis" && inGrid && !inPartition) {
        doc.axes.push_back({in.requireAttr("axisLabel"), attrNumber(in, "lowerBound"),
                            attrNumber(in, "upperBound"), attrNumber(in, "resolution")});
    } else if (name == "extension" && in.attr("materialSet")) {
        parseMaterialSet(in, *in.attr("materialSet"), doc);
    } else if (name == "partition") {
        doc.stacks.emplace_back();
        doc.stacks.back().where = in.here();
    } else if (inPartition && name == "axisextent") {
        doc.stacks.back().extent[asciiLower(in.requireAttr("axisLabel"))] = {
            attrNumber(in, "lowerBound"), attrNumber(in, "upperBound")};
    } else if (inPartition && name == "axis") {
        doc.stacks.back().bottom = attrNumber(in, "lowerBound");
        doc.stacks.back().top = attrNumber(in, "upperBound");
    } else if (inPartition && name == "displacement") {
        doc.stacks.back().bottoms = positions(in, in.requireAttr("directPosition"));
    } else if (inPartition && name == "materialset") {
        doc.stacks.back().codes = splitList(in.readText());
    }
}

ThesisDoc parseThesis(XmlIn& in) {
    ThesisDoc doc;
    bool inGrid = false;
    int partitionDepth = 0;
    if (in.isEmpty())
        in.fail("the SBRT document is empty");
    int depth = 1;
    while (depth > 0 && in.next()) {
        if (in.kind() == XmlNode::Start) {
            const bool partition = asciiLower(in.local()) == "partition";
            onStart(in, doc, partitionDepth > 0, inGrid);
            if (in.kind() == XmlNode::Start && !in.isEmpty()) {
                ++depth;
                if (partition || partitionDepth)
                    ++partitionDepth;
            }
        } else if (in.kind() == XmlNode::End) {
            --depth;
            if (partitionDepth)
                --partitionDepth;
            if (asciiLower(in.local()) == "regulargrid")
                inGrid = false;
        }
    }
    return doc;
}

Grid2D thesisGrid(const XmlIn& in, const ThesisDoc& doc, int& xAxis, int& yAxis) {
    if (doc.axes.size() != 2)
        in.fail("the RegularGrid needs two CIS:Axis elements");
    xAxis = -1;
    yAxis = -1;
    for (int a = 0; a < 2; ++a) {
        const std::string l = asciiLower(doc.axes[a].label);
        if (l == "long" || l == "lon" || l == "x" || l == "e" || l == "easting")
            xAxis = a;
        if (l == "lat" || l == "y" || l == "n" || l == "northing")
            yAxis = a;
    }
    if (xAxis < 0 || yAxis < 0) {
        xAxis = 0; // unknown labels: first axis along x
        yAxis = 1;
    }
    Grid2D g;
    auto count = [&](const ThesisAxis& a) {
        const double n = std::round((a.upper - a.lower) / a.resolution);
        if (!(a.resolution > 0.0) || !(n >= 1.0) || n > 1e7)
            in.fail("axis " + a.label + " bounds and resolution give no whole number of cells");
        return std::uint32_t(n);
    };
    const ThesisAxis &ax = doc.axes[xAxis], &ay = doc.axes[yAxis];
    g.x0 = ax.lower;
    g.y0 = ay.lower;
    g.dx = ax.resolution;
    g.dy = ay.resolution;
    g.nx = count(ax);
    g.ny = count(ay);
    if (g.cellCount() > maxCellsFor(in.source().size()))
        in.fail("a grid of " + std::to_string(g.nx) + " x " + std::to_string(g.ny) +
                " cells is more than this file can describe; refusing it");
    return g;
}
} // namespace

StackGrid readThesisDocument(XmlIn& in, const GmlReadOptions& options) {
    ThesisDoc doc = parseThesis(in);
    int xAxis = 0, yAxis = 1;
    const Grid2D g = thesisGrid(in, doc, xAxis, yAxis);
    MaterialTable table;
    std::map<std::string, MaterialId> idOf;
    for (const auto& [name, code] : doc.materials) {
        if (code == "u") {
            table.set(kUnknownMaterial, {name, code, std::nullopt});
            idOf[code] = kUnknownMaterial;
        } else {
            idOf[code] = table.add({name, code, std::nullopt});
        }
    }
    double zBase = INFINITY;
    for (const auto& s : doc.stacks)
        zBase = std::min(zBase, s.bottom);
    if (doc.stacks.empty())
        zBase = 0.0;
    std::vector<const ThesisStack*> byCell(g.cellCount(), nullptr);
    const std::string lx = asciiLower(doc.axes[xAxis].label),
                      ly = asciiLower(doc.axes[yAxis].label);
    for (const auto& s : doc.stacks) {
        if (!s.extent.count(lx) || !s.extent.count(ly))
            in.failAt(s.where, "the partition's envelope lacks the axes " + lx + " and " + ly);
        auto cell =
            g.cellAt(s.extent.at(lx).first + 0.5 * g.dx, s.extent.at(ly).first + 0.5 * g.dy);
        if (!cell)
            in.failAt(s.where, "the partition lies outside the grid");
        auto& slot = byCell[g.cellNumber(*cell)];
        if (slot)
            in.failAt(s.where, "two partitions cover the same cell");
        if (s.bottoms.size() != s.codes.size())
            in.failAt(s.where, std::to_string(s.codes.size()) + " materials for " +
                                   std::to_string(s.bottoms.size()) + " displacement positions");
        slot = &s;
    }
    StackGridBuilder builder(g, zBase, table);
    for (const ThesisStack* s : byCell) {
        std::vector<MaterialId> m;
        std::vector<float> tops;
        for (std::size_t k = 0; s && k < s->bottoms.size(); ++k) {
            if (!idOf.count(s->codes[k]))
                in.failAt(s->where, "material code '" + s->codes[k] + "' is not in materialSet");
            const double top = k + 1 < s->bottoms.size() ? s->bottoms[k + 1] : s->top;
            if (k == 0 && s->bottoms[0] > zBase) {
                m.push_back(kUnknownMaterial);
                tops.push_back(relativeTop(s->bottoms[0], zBase));
            }
            m.push_back(idOf.at(s->codes[k]));
            tops.push_back(relativeTop(top, zBase));
            if (!(tops.back() > (tops.size() > 1 ? tops[tops.size() - 2] : 0.0f)))
                in.failAt(s->where, "heights do not increase within the stack");
        }
        builder.appendStack(m, tops);
    }
    try {
        StackGrid grid = builder.finish(options.narrowOffsetLimit);
        reportProgress(options.progress, "reading GML", 1.0);
        return grid;
    } catch (const ValueError& e) {
        in.failAt(doc.stacks.empty() ? XmlLocation{} : doc.stacks.front().where, e.what());
    }
}

} // namespace strata::io::gml
