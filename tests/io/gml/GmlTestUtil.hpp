#pragma once
// Shared fixtures of the SBRT-GML tests: hand-made grids, the shared OGC schemas (a missing
// ../shared fails the test, never skips it), xmllint, and read-error expectations.

#include "strata/core/StackGridBuilder.hpp"
#include "strata/io/gml/GmlValidation.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/util/Error.hpp"
#include "support/RunCommand.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

namespace strata::io::gmltest {

/// The source tree (compile definition of the test target).
inline std::filesystem::path sourceDir() { return STRATA_SOURCE_DIR; }

/// shared/ogc-schemas beside the checkout, or $STRATA_OGC_SCHEMAS; fails the test if missing.
inline std::filesystem::path ogcDir() {
    if (const char* env = std::getenv("STRATA_OGC_SCHEMAS"); env && *env)
        return env;
    auto dir = (sourceDir() / ".." / "shared" / "ogc-schemas").lexically_normal();
    if (!std::filesystem::exists(dir / "catalog.xml"))
        ADD_FAILURE() << "the offline OGC schemas are missing: expected " << dir / "catalog.xml"
                      << " (a checkout needs ../shared beside it, or set STRATA_OGC_SCHEMAS)";
    return dir;
}

/// The schema paths of this checkout.
inline GmlSchemaPaths schemaPaths() {
    GmlSchemaSearch search;
    search.ogcSchemaDir = ogcDir();
    search.adeSchemaDir = sourceDir() / "schema";
    return findGmlSchemas(search);
}

/// Result of running xmllint --schema on a file.
struct LintResult {
    int status = -1;    ///< exit status: 0 valid, 3 invalid, 5 schema does not compile
    std::string output; ///< stdout + stderr
};

/// Run the real xmllint offline with both catalogs against `schema` (a path or URL).
inline LintResult xmllint(const std::filesystem::path& file, const std::string& schema) {
    if (test::runCommand("command -v xmllint").exitCode != 0) {
        ADD_FAILURE() << "xmllint not found on PATH; install libxml2-utils";
        return {};
    }
    const std::string catalogs = (ogcDir() / "catalog.xml").string() + " " +
                                 (sourceDir() / "schema" / "catalog.xml").string();
    auto r = test::runCommand("XML_CATALOG_FILES=" + test::shellQuote(catalogs) +
                              " xmllint --nonet --noout --schema " + test::shellQuote(schema) +
                              " " + test::shellQuote(file.string()) + " 2>&1");
    return {r.exitCode, r.out + r.err};
}

/// The published URL of the ADE schema, resolved by schema/catalog.xml.
inline const char* kAdeSchemaUrl = "http://strata.example.org/sbrt/1.0/sbrt.xsd";

/// A projected grid with a nontrivial origin.
inline Grid2D smallGrid(std::uint32_t nx, std::uint32_t ny, std::string srs = "EPSG:28992") {
    return Grid2D{155000.25, 463000.5, 10.0, 5.0, nx, ny, std::move(srs)};
}

/// Unknown plus three materials, with and without colours.
inline MaterialTable sampleMaterials() {
    MaterialTable t;
    t.add({"clay", "1", Rgb{0, 146, 0}});
    t.add({"fine sand", "2", std::nullopt});
    t.add({"gravel & \"coarse\" <wet>", "AGS:GR", Rgb{255, 200, 7}});
    return t;
}

/// Stacks of 0 to 4 intervals with odd tops; `emptyEvery` > 0 empties every n-th stack.
inline StackGrid patternGrid(std::uint32_t nx, std::uint32_t ny, std::uint32_t emptyEvery = 0,
                             std::string srs = "EPSG:28992") {
    StackGridBuilder b(smallGrid(nx, ny, std::move(srs)), -31.25, sampleMaterials());
    for (std::uint64_t c = 0; c < std::uint64_t(nx) * ny; ++c) {
        std::size_t n = (emptyEvery && c % emptyEvery == 0) ? 0 : 1 + (c * 7 + 3) % 4;
        std::vector<MaterialId> m;
        std::vector<float> top;
        float z = 0.0f;
        for (std::size_t k = 0; k < n; ++k) {
            m.push_back(static_cast<MaterialId>(1 + (c + k) % 3));
            z += 0.3f + 0.0137f * float(c % 11) + float(k) * 1.7f;
            top.push_back(z);
        }
        b.appendStack(m, top);
    }
    return b.finish();
}

/// Writer options for an encoding.
inline GmlWriteOptions encodingOptions(GmlEncoding e, std::uint32_t tile = 64) {
    GmlWriteOptions o;
    o.encoding = e;
    o.tileSize = tile;
    o.keepAllMaterials = true;
    return o;
}

/// Replace the first occurrence of `from` (which must exist) in a file.
inline void editFile(const std::filesystem::path& path, const std::string& from,
                     const std::string& to) {
    std::string text = test::readFile(path);
    auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << path;
    text.replace(at, from.size(), to);
    test::writeFile(path, text);
}

/// Expect readGml to throw exactly an E whose message names the file and holds `fragment`.
template <class E = ParseError>
std::string expectReadError(const std::filesystem::path& path, const std::string& fragment) {
    try {
        (void)readGml(path);
        ADD_FAILURE() << "reading " << path << " did not throw";
    } catch (const E& e) {
        std::string message = e.what();
        EXPECT_NE(message.find(path.string() + ":"), std::string::npos) << message;
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "expected '" << fragment << "' in: " << message;
        return message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type for " << path << ": " << e.what();
    }
    return {};
}

} // namespace strata::io::gmltest
