// Where the schemas are: explicit folders, environment variables, then the usual places
// relative to the source tree, the executable and the working folder.

#include "strata/io/gml/GmlValidation.hpp"
#include "strata/util/Error.hpp"

#include <cstdlib>
#include <system_error>
#include <unistd.h>

#ifndef STRATA_SOURCE_DIR
#define STRATA_SOURCE_DIR ""
#endif

namespace strata::io {

namespace {
namespace fs = std::filesystem;

fs::path executableDir() {
    std::error_code ec;
    auto exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

/// `dir` and every folder above it.
std::vector<fs::path> selfAndParents(fs::path dir) {
    std::vector<fs::path> out;
    for (; !dir.empty(); dir = dir.parent_path()) {
        out.push_back(dir);
        if (dir == dir.parent_path())
            break;
    }
    return out;
}

/// The first candidate folder holding `file`; records every candidate in `tried`.
std::optional<fs::path> firstWith(const std::vector<fs::path>& candidates, const char* file,
                                  std::string& tried) {
    for (const auto& dir : candidates) {
        if (dir.empty())
            continue;
        tried += "\n  " + (dir / file).string();
        std::error_code ec;
        if (fs::is_regular_file(dir / file, ec))
            return fs::absolute(dir).lexically_normal();
    }
    return std::nullopt;
}

std::vector<fs::path> candidates(const fs::path& explicitDir, const char* env,
                                 const fs::path& sourceRelative, const fs::path& tail) {
    if (!explicitDir.empty())
        return {explicitDir};
    std::vector<fs::path> dirs;
    if (const char* v = std::getenv(env); v && *v)
        return {fs::path(v)};
    if (!std::string(STRATA_SOURCE_DIR).empty())
        dirs.push_back(fs::path(STRATA_SOURCE_DIR) / sourceRelative);
    std::error_code ec;
    for (const auto& base : {executableDir(), fs::current_path(ec)})
        for (const auto& d : selfAndParents(base))
            dirs.push_back(d / tail);
    return dirs;
}
} // namespace

GmlSchemaPaths findGmlSchemas(const GmlSchemaSearch& search) {
    GmlSchemaPaths paths;
    std::string tried;
    auto ogc = firstWith(candidates(search.ogcSchemaDir, "STRATA_OGC_SCHEMAS",
                                    fs::path("..") / "shared" / "ogc-schemas",
                                    fs::path("shared") / "ogc-schemas"),
                         "catalog.xml", tried);
    if (!ogc)
        throw IoError("cannot find the offline OGC schemas (catalog.xml of shared/ogc-schemas); "
                      "looked for:" +
                      tried + "\nset STRATA_OGC_SCHEMAS to the folder");
    tried.clear();
    auto ade = firstWith(candidates(search.adeSchemaDir, "STRATA_SCHEMA_DIR", "schema", "schema"),
                         "sbrt-1.0.xsd", tried);
    if (!ade)
        throw IoError("cannot find the SBRT-GML schema (schema/sbrt-1.0.xsd); looked for:" + tried +
                      "\nset STRATA_SCHEMA_DIR to the folder");
    paths.ogcCatalog = *ogc / "catalog.xml";
    paths.adeSchema = *ade / "sbrt-1.0.xsd";
    paths.adeCatalog = *ade / "catalog.xml";
    return paths;
}

} // namespace strata::io
