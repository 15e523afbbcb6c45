#pragma once
/// @file GmlValidation.hpp
/// @brief Offline validation of SBRT-GML (and any CIS 1.1 GML) documents: XML Schema
/// validation against the Strata ADE schema, CIS 1.1 and GML 3.2.1 through XML catalogs, then
/// the consistency checks of readGml.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

/// Where to look for the schemas; empty members mean "search".
struct GmlSchemaSearch {
    std::filesystem::path ogcSchemaDir; ///< folder holding the OGC catalog.xml, if given
    std::filesystem::path adeSchemaDir; ///< folder holding sbrt-1.0.xsd and catalog.xml
};

/// The schema files validation uses.
struct GmlSchemaPaths {
    std::filesystem::path ogcCatalog; ///< OASIS catalog of the offline OGC schemas
    std::filesystem::path adeCatalog; ///< catalog mapping the ADE schema URL to its file
    std::filesystem::path adeSchema;  ///< the ADE schema, sbrt-1.0.xsd
};

/// Find the schemas. OGC: the explicit folder, else $STRATA_OGC_SCHEMAS, else
/// ../shared/ogc-schemas beside the source tree, the executable (and its parents) or the
/// working folder (and its parents). ADE: the explicit folder, else $STRATA_SCHEMA_DIR, else
/// the source tree's schema/, else schema/ beside the executable or working folder (and
/// parents). Throws IoError naming every place it looked.
GmlSchemaPaths findGmlSchemas(const GmlSchemaSearch& search = {});

/// Verdict of validateGml.
struct GmlValidation {
    bool schemaValid = false;          ///< XML Schema validation passed
    bool consistent = false;           ///< readGml's consistency checks passed (SBRT files)
    bool isSbrt = false;               ///< the document is SBRT-GML (else only XSD applies)
    std::vector<std::string> messages; ///< "file:line: message" per problem, in order
    /// True if every check that applies passed.
    bool ok() const { return schemaValid && (consistent || !isSbrt); }
};

/// Validate offline: the document must not have a DOCTYPE; then XML Schema validation (the
/// ADE schema, which imports CIS 1.1 and GML 3.2.1 by URL, resolved through both catalogs;
/// network access is refused); then, for SBRT-GML documents, readGml's consistency checks.
/// A document that is not SBRT-GML (e.g. an official CIS example) gets the schema step only.
/// Throws IoError if the schemas cannot be loaded; problems of the document are messages.
GmlValidation validateGml(const std::filesystem::path& path, const GmlSchemaPaths& schemas);

} // namespace strata::io
