// writeGml: options, the root element and the order of its children; the encodings write their
// partitions in GmlWriteStandard.cpp and GmlWriteCompact.cpp.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlWrite.hpp"
#include "io/common/Libxml.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>

namespace strata::io {

std::string_view gmlEncodingName(GmlEncoding encoding) {
    return encoding == GmlEncoding::Standard ? "standard" : "compact";
}

GmlEncoding parseGmlEncoding(std::string_view name) {
    if (name == "standard")
        return GmlEncoding::Standard;
    if (name == "compact")
        return GmlEncoding::Compact;
    throw ValueError("GML encoding '" + std::string(name) + "' is not one of standard, compact");
}

namespace gml {
namespace {
bool isNameStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isNameChar(char c) { return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

/// swe:field names of the properties: NCNames, unique, distinct from material and top.
std::vector<std::string> fieldNames(const std::vector<PropertyColumn>& props) {
    std::vector<std::string> names{kMaterialField, kTopField};
    for (const auto& p : props) {
        std::string base = p.name;
        for (char& c : base)
            if (!isNameChar(c))
                c = '_';
        if (base.empty() || !isNameStart(base.front()))
            base = "p_" + base;
        std::string name = base;
        for (int n = 2; std::find(names.begin(), names.end(), name) != names.end(); ++n)
            name = base + "_" + std::to_string(n);
        names.push_back(name);
    }
    names.erase(names.begin(), names.begin() + 2);
    return names;
}

void checkWritable(const StackGrid& grid, const std::filesystem::path& path,
                   const GmlWriteOptions& options) {
    const std::string where = path.string() + ": cannot write SBRT-GML: ";
    if (options.tileSize < 1 || options.tileSize > kMaxTileSize)
        throw ValueError(where + "tile size " + std::to_string(options.tileSize) +
                         " cells is not in 1-" + std::to_string(kMaxTileSize));
    try {
        grid.validate();
    } catch (const ValueError& e) {
        throw ValueError(where + e.what());
    }
}

void writeRoot(WriteContext& ctx, bool compact) {
    XmlOut& out = ctx.out;
    out.start(compact ? "sbrt:StackCoverage" : "cis:GeneralGridCoverage");
    out.attr("xmlns:cis", kNsCis);
    out.attr("xmlns:gml", kNsGml);
    out.attr("xmlns:swe", kNsSwe);
    out.attr("xmlns:xlink", kNsXlink);
    out.attr("xmlns:sbrt", kNsSbrt);
    out.attr("xmlns:xsi", kNsXsi);
    out.attr("xsi:schemaLocation",
             std::string(kNsCis) + " " + kCisSchemaUrl + " " + kNsSbrt + " " + kSbrtSchemaUrl);
    out.attr("gml:id", kCoverageId);
    writeCoverageHeader(ctx);
    if (ctx.grid.intervalCount() == 0)
        writeEmptyDomain(ctx);
    else if (compact)
        writeCompactPartitions(ctx);
    else
        writeStandardPartitions(ctx);
    writeRangeType(ctx);
    if (compact) {
        writeStackModel(ctx);
    } else {
        // Lax content of cis:Metadata: a CIS reader without the ADE schema skips it.
        out.start("cis:Metadata");
        writeStackModel(ctx);
        out.end();
    }
    out.end();
}
} // namespace
} // namespace gml

void writeGml(const StackGrid& grid, const std::filesystem::path& path,
              const GmlWriteOptions& options) {
    gml::checkWritable(grid, path, options);
    xml::initLibxml();
    AtomicFile file(path);
    {
        gml::XmlOut out(file.tempPath(), path);
        gml::WriteContext ctx{grid, options, out, gml::crsForSrs(grid.grid().srs),
                              gml::fieldNames(grid.properties())};
        reportProgress(options.progress, "writing GML", 0.0);
        gml::writeRoot(ctx, options.encoding == GmlEncoding::Compact);
        out.finish();
    }
    file.commit();
    reportProgress(options.progress, "writing GML", 1.0);
}

} // namespace strata::io
