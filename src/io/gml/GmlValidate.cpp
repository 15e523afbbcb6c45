// validateGml: XML Schema validation offline through the catalogs, then readGml's checks.

#include "strata/io/gml/GmlValidation.hpp"

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlRead.hpp"
#include "io/common/Libxml.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/SourceLocation.hpp"

#include <libxml/xmlschemas.h>

#include <algorithm>
#include <memory>

namespace strata::io {

namespace {
/// Messages beyond this many are summarised, so a broken huge file gives a readable report.
constexpr std::size_t kMaxMessages = 50;

struct Messages {
    std::string file; ///< named when libxml2 gives no file
    std::vector<std::string> list;
    std::size_t dropped = 0;
};

void collect(void* data, xmlErrorPtr e) {
    auto* m = static_cast<Messages*>(data);
    if (!e || e->level < XML_ERR_ERROR)
        return;
    if (m->list.size() >= kMaxMessages) {
        ++m->dropped;
        return;
    }
    std::string text = e->message ? e->message : "schema error";
    while (!text.empty() && text.back() == '\n')
        text.pop_back();
    const SourceLocation at{e->file ? std::string(e->file) : m->file,
                            std::uint32_t(std::max(0, e->line))};
    m->list.push_back(at.str() + ": " + text);
}

struct SchemaDeleter {
    void operator()(xmlSchemaPtr s) const { xmlSchemaFree(s); }
};
using SchemaPtr = std::unique_ptr<xmlSchema, SchemaDeleter>;

SchemaPtr compileSchema(const GmlSchemaPaths& schemas) {
    xml::loadCatalog(schemas.ogcCatalog);
    if (!schemas.adeCatalog.empty())
        xml::loadCatalog(schemas.adeCatalog);
    Messages errors;
    errors.file = schemas.adeSchema.string();
    xmlSchemaParserCtxtPtr parser = xmlSchemaNewParserCtxt(schemas.adeSchema.c_str());
    if (!parser)
        throw IoError(schemas.adeSchema.string() + ": cannot read the schema");
    xmlSchemaSetParserStructuredErrors(parser, collect, &errors);
    SchemaPtr schema(xmlSchemaParse(parser));
    xmlSchemaFreeParserCtxt(parser);
    if (!schema)
        throw IoError(schemas.adeSchema.string() + ": the schema does not compile (are the OGC " +
                      "schemas at " + schemas.ogcCatalog.parent_path().string() + "?): " +
                      (errors.list.empty() ? std::string("unknown error") : errors.list.front()));
    return schema;
}

/// The root kind, and whether a cis:GeneralGridCoverage carries an sbrt:StackModel; throws
/// ParseError for malformed XML and DOCTYPEs (checked before any schema step).
bool scanIsSbrt(const std::filesystem::path& path) {
    gml::XmlIn in(gml::XmlSource{path, std::nullopt, "SBRT-GML"});
    gml::RootKind kind = gml::RootKind::Unknown;
    while (in.next()) {
        if (in.kind() != gml::XmlNode::Start)
            continue;
        if (kind == gml::RootKind::Unknown) {
            kind = gml::rootKind(in);
            if (kind == gml::RootKind::Compact || kind == gml::RootKind::Thesis)
                return true;
            if (kind != gml::RootKind::Standard)
                return false;
        } else if (in.is(gml::kNsSbrt, "StackModel")) {
            return true;
        }
    }
    return false;
}
} // namespace

GmlValidation validateGml(const std::filesystem::path& path, const GmlSchemaPaths& schemas) {
    GmlValidation result;
    xml::initLibxml();
    SchemaPtr schema = compileSchema(schemas);
    try {
        result.isSbrt = scanIsSbrt(path);
    } catch (const ParseError& e) {
        result.messages.push_back(e.what());
        return result;
    }
    Messages problems;
    problems.file = path.string();
    xmlSchemaValidCtxtPtr valid = xmlSchemaNewValidCtxt(schema.get());
    if (!valid)
        throw IoError("cannot create a schema validation context");
    xmlSchemaSetValidStructuredErrors(valid, collect, &problems);
    int rc = 0;
    {
        xml::NoExternalLoads noLoads; // the document may load nothing, even locally
        rc = xmlSchemaValidateFile(valid, path.c_str(), XML_PARSE_NONET);
    }
    xmlSchemaFreeValidCtxt(valid);
    result.schemaValid = rc == 0;
    result.messages = std::move(problems.list);
    if (problems.dropped)
        result.messages.push_back("... and " + std::to_string(problems.dropped) +
                                  " more schema errors");
    if (rc != 0 && result.messages.empty())
        result.messages.push_back(path.string() + ": schema validation failed (code " +
                                  std::to_string(rc) + ")");
    if (!result.isSbrt)
        return result;
    try {
        (void)readGml(path);
        result.consistent = true;
    } catch (const Error& e) {
        result.messages.push_back(e.what());
    }
    return result;
}

} // namespace strata::io
