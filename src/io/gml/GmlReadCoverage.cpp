// The root coverage: its envelope (which fixes the axes), the partitions or the empty domain,
// the range type and the model description, in the order CIS prescribes.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlRead.hpp"
#include "io/gml/NumberText.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace strata::io::gml {

double doubleAttr(const XmlIn& in, const char* name) {
    const std::string text = in.requireAttr(name);
    double v = 0.0;
    if (!parseNumber(text, v) || !std::isfinite(v))
        in.fail(std::string("attribute ") + name + " = '" + text + "' is not a finite number");
    return v;
}

std::uint64_t integerAttr(const XmlIn& in, const char* name) {
    const std::string text = in.requireAttr(name);
    std::uint64_t v = 0;
    if (!parseNumber(text, v))
        in.fail(std::string("attribute ") + name + " = '" + text +
                "' is not a non-negative integer");
    return v;
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    TokenCursor tokens(text);
    for (std::string_view t; tokens.next(t);)
        items.emplace_back(t);
    return items;
}

bool nextChild(XmlIn& in) {
    while (in.next()) {
        if (in.kind() == XmlNode::Start)
            return true;
        if (in.kind() == XmlNode::End)
            return false;
    }
    return false;
}

void ReadDoc::noteMaterial(MaterialId id, const XmlIn& in, long offset) {
    if (used.empty()) {
        used.assign(std::size_t(1) << 16, false);
        firstUse.resize(used.size());
    }
    if (used[id])
        return;
    used[id] = true;
    firstUse[id] = in.here(offset);
}

RootKind rootKind(const XmlIn& in) {
    if (in.is(kNsSbrt, "StackCoverage"))
        return RootKind::Compact;
    if (in.is(kNsCis, "GeneralGridCoverage"))
        return RootKind::Standard;
    if (in.kind() == XmlNode::Start && in.local() == "StackBasedTerrain")
        return RootKind::Thesis;
    return RootKind::Unknown;
}

namespace {
/// Model coordinate of an axis label (CIS and EPSG spellings, any case).
std::optional<AxisRole> roleOfLabel(std::string label) {
    std::transform(label.begin(), label.end(), label.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* x : {"x", "e", "easting", "long", "lon", "longitude"})
        if (label == x)
            return AxisRole::X;
    for (const char* y : {"y", "n", "northing", "lat", "latitude"})
        if (label == y)
            return AxisRole::Y;
    for (const char* h : {"h", "z", "height", "elevation"})
        if (label == h)
            return AxisRole::Height;
    return std::nullopt;
}

void readRootEnvelope(XmlIn& in, ReadDoc& doc) {
    AxisLayout axes;
    axes.srsName = in.requireAttr("srsName");
    const auto labels = splitList(in.requireAttr("axisLabels"));
    if (labels.size() != 3)
        in.fail("the coverage envelope has " + std::to_string(labels.size()) +
                " axis labels; an SBRT is 3-D (two horizontal axes and height)");
    bool seen[3] = {false, false, false};
    for (int a = 0; a < 3; ++a) {
        auto role = roleOfLabel(labels[a]);
        if (!role || seen[int(*role)])
            in.fail("axis label '" + labels[a] + "' does not name a distinct horizontal or " +
                    "vertical axis (expected e.g. X Y H, E N H or Lat Long h)");
        seen[int(*role)] = true;
        axes.labels[a] = labels[a];
        axes.roles[a] = *role;
    }
    int extents = 0;
    bool haveBase = false;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (!in.is(kNsCis, "AxisExtent")) {
                in.skip();
                continue;
            }
            if (extents >= 3 || in.requireAttr("axisLabel") != axes.labels[extents])
                in.fail("cis:AxisExtent axisLabel does not follow the envelope's axisLabels '" +
                        axes.labels[0] + " " + axes.labels[1] + " " + axes.labels[2] + "'");
            if (axes.roles[extents] == AxisRole::Height) {
                axes.baseM = doubleAttr(in, "lowerBound");
                haveBase = true;
            }
            ++extents;
            in.skip();
        }
    if (extents != 3 || !haveBase)
        in.fail("the coverage envelope needs one cis:AxisExtent per axis (3)");
    doc.axes = axes;
}

/// The domain and range of a model without intervals: every cell holds "0" (unknown).
void readEmptyRange(XmlIn& in, ReadDoc& doc) {
    std::uint64_t count = 0;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (!in.is(kNsCis, "DataBlock") || in.isEmpty())
                in.fail("expected a cis:DataBlock");
            while (nextChild(in)) {
                if (!in.is(kNsCis, "V"))
                    in.fail("expected cis:V values");
                std::uint64_t v = 1;
                const std::string& text = in.readText();
                TokenCursor t(text);
                std::string_view token;
                // Checked once the document is known to be SBRT (a plain CIS coverage has
                // other values here and is refused for lacking an sbrt:StackModel).
                if ((!t.next(token) || !parseNumber(token, v) || v != 0) && !doc.nonZeroValue)
                    doc.nonZeroValue = in.here();
                ++count;
            }
        }
    doc.emptyDomainValues = count;
}

void readMetadata(XmlIn& in, ReadDoc& doc) {
    if (in.isEmpty())
        return;
    while (nextChild(in)) {
        if (in.is(kNsSbrt, "StackModel"))
            readStackModel(in, doc);
        else
            in.skip();
    }
}
} // namespace

void readCoverage(XmlIn& in, ReadDoc& doc) {
    if (in.isEmpty())
        in.fail("the coverage is empty");
    while (nextChild(in)) {
        if (in.is(kNsCis, "Envelope")) {
            readRootEnvelope(in, doc);
        } else if (in.is(kNsCis, "PartitionSet")) {
            if (!doc.axes)
                in.fail("cis:Envelope must come before cis:PartitionSet");
            readPartitionSet(in, doc);
        } else if (in.is(kNsCis, "RangeSet")) {
            readEmptyRange(in, doc);
        } else if (in.is(kNsCis, "RangeType")) {
            readRangeType(in, doc);
        } else if (in.is(kNsCis, "Metadata")) {
            readMetadata(in, doc);
        } else if (in.is(kNsSbrt, "StackModel")) {
            readStackModel(in, doc);
        } else {
            in.skip(); // gml:description, cis:CoverageFunction, cis:DomainSet, ...
        }
    }
}

} // namespace strata::io::gml
