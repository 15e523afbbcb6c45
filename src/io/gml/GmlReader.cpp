// readGml: open the document, dispatch on its root element, assemble the grid.

#include "io/gml/GmlRead.hpp"
#include "strata/util/Error.hpp"

namespace strata::io {

namespace gml {
namespace {
/// Move to the root element (DOCTYPE and malformed prologs throw in XmlIn::next).
void toRoot(XmlIn& in) {
    while (in.next())
        if (in.kind() == XmlNode::Start)
            return;
    in.fail("the document has no root element");
}
} // namespace

StackGrid readGmlSource(const XmlSource& source, const GmlReadOptions& options) {
    XmlSource named = source;
    named.format = "SBRT-GML";
    XmlIn in(std::move(named));
    toRoot(in);
    reportProgress(options.progress, "reading GML", 0.0);
    switch (rootKind(in)) {
    case RootKind::Thesis:
        return readThesisDocument(in, options);
    case RootKind::Unknown:
        in.fail("not an SBRT-GML document: the root element is {" + std::string(in.ns()) + "}" +
                std::string(in.local()) +
                "; expected sbrt:StackCoverage or a "
                "cis:GeneralGridCoverage holding an sbrt:StackModel");
    default:
        break;
    }
    ReadDoc doc;
    doc.progress = options.progress;
    doc.rootWhere = in.here();
    readCoverage(in, doc);
    // Anything after the root is a parse error libxml2 reports; read to the end to see it.
    while (in.next()) {
    }
    StackGrid grid = assembleGrid(in, doc, options);
    reportProgress(options.progress, "reading GML", 1.0);
    return grid;
}
} // namespace gml

StackGrid readGml(const std::filesystem::path& path, const GmlReadOptions& options) {
    return gml::readGmlSource(gml::XmlSource{path, std::nullopt, "SBRT-GML"}, options);
}

bool isSbrtGml(const std::filesystem::path& path) {
    try {
        gml::XmlIn in(gml::XmlSource{path, std::nullopt, "SBRT-GML"});
        while (in.next())
            if (in.kind() == gml::XmlNode::Start)
                return gml::rootKind(in) != gml::RootKind::Unknown;
    } catch (const Error&) {
    }
    return false;
}

} // namespace strata::io
