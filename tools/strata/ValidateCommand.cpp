// strata validate FILE.gml: offline XML Schema validation (ADE + CIS 1.1 + GML 3.2.1 through
// XML catalogs) and the consistency checks XSD cannot make; exit 0 only when both pass.

#include "Command.hpp"
#include "CrashGuard.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/io/gml/GmlValidation.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cctype>

#include <ostream>

namespace strata::cli {

namespace {
struct ValidateArgs {
    std::string input;
    std::string ogcSchemas, schemaDir;
    bool quiet = false;
};

// Refuse a file whose extension names only other formats of the table (a .nc, .json, .vtu,
// ...): schema validation of it would only report that it is not XML.
void requireGmlExtension(const std::string& file) {
    auto e = std::filesystem::path(file).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    std::string names;
    for (const auto& f : io::modelFormats()) {
        if (std::find(f.extensions.begin(), f.extensions.end(), e) == f.extensions.end()) continue;
        if (f.format == io::ModelFormat::Gml) return;
        names += (names.empty() ? "" : ", ") + std::string(f.name);
    }
    if (!names.empty())
        throw UnsupportedError(file + ": validate checks GML documents, not '" + e +
                               "' files (formats " + names + "); convert it to .gml first "
                               "('strata convert " + file + " model.gml')");
}
} // namespace

Runner declareValidate(CLI::App& app) {
    auto a = std::make_shared<ValidateArgs>();
    app.footer("Validates offline: the OGC schemas are looked up in --ogc-schemas, "
               "$STRATA_OGC_SCHEMAS or ../shared/ogc-schemas; the Strata ADE schema in "
               "--schema-dir, $STRATA_SCHEMA_DIR or the source tree's schema/. Network access is "
               "refused. Prints each problem as file:line: message and a one-line verdict.");
    app.add_option("FILE", a->input, "GML document (SBRT-GML or any CIS 1.1 coverage)")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--ogc-schemas", a->ogcSchemas, "folder of the offline OGC schemas (with "
                                                   "catalog.xml)")->check(CLI::ExistingDirectory);
    app.add_option("--schema-dir", a->schemaDir, "folder of the Strata ADE schema")
        ->check(CLI::ExistingDirectory);
    app.add_flag("-q,--quiet", a->quiet, "print only the verdict");
    return [a](const Streams& s) {
        requireGmlExtension(a->input);
        auto schemas = io::findGmlSchemas({a->ogcSchemas, a->schemaDir});
        auto v = [&] {
            ReadCrashGuard guard(a->input); // libxml2 parses the file
            return io::validateGml(a->input, schemas);
        }();
        if (!a->quiet)
            for (const auto& m : v.messages) s.out << m << "\n";
        const char* kind = v.isSbrt ? "SBRT-GML" : "CIS 1.1 GML";
        if (v.ok()) {
            s.out << a->input << ": valid " << kind << " (schema"
                  << (v.isSbrt ? " and consistency checks pass)" : " check passes)") << "\n";
            return 0;
        }
        s.out << a->input << ": INVALID " << kind << " ("
              << (v.schemaValid ? "schema valid" : "schema invalid") << ", "
              << (!v.isSbrt ? "no consistency checks" : v.consistent ? "consistent" : "inconsistent")
              << ")\n";
        return 1;
    };
}

} // namespace strata::cli
