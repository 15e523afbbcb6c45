// What we write is valid: the real xmllint (offline, both catalogs) and validateGml accept it;
// the standard encoding is plain CIS 1.1 (valid against cisAll.xsd alone); the official CIS
// 1.1 examples pass the schema step exactly when xmllint says they are valid.

#include "GmlTestUtil.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"

namespace strata::io {
namespace {
using namespace gmltest;
using test::TempDir;

/// A model with properties, flags, empty stacks and several tiles.
StackGrid richGrid() {
    StackGrid grid = patternGrid(9, 7, 5);
    PropertyColumn density{"density", "kg/m3", {}};
    for (std::size_t k = 0; k < grid.intervalCount(); ++k)
        density.values.push_back(1500.0f + float(k));
    grid.addProperty(density);
    std::vector<std::uint8_t> flags(grid.cellCount(), 0);
    flags[3] = kCellFlagBorehole;
    grid.setCellFlags(flags);
    return grid;
}

class GmlSchema : public ::testing::TestWithParam<GmlEncoding> {
  protected:
    TempDir m_dir{"gml_schema"};
};

TEST_P(GmlSchema, XmllintAcceptsWhatWeWrite) {
    for (const char* srs : {"EPSG:7415", "EPSG:4326", ""}) {
        SCOPED_TRACE(srs);
        StackGrid grid = richGrid();
        Grid2D g = grid.grid();
        g.srs = srs;
        StackGridBuilder b(g, grid.zBase(), grid.materials());
        for (std::uint64_t c = 0; c < grid.cellCount(); ++c)
            b.appendStack(grid.stack(c).material, grid.stack(c).top);
        auto path = m_dir / "model.gml";
        writeGml(b.finish(), path, encodingOptions(GetParam(), 4));
        auto lint = xmllint(path, kAdeSchemaUrl);
        EXPECT_EQ(lint.status, 0) << lint.output;
        EXPECT_NE(lint.output.find("validates"), std::string::npos) << lint.output;
    }
    auto path = m_dir / "rich.gml";
    writeGml(richGrid(), path, encodingOptions(GetParam(), 4));
    auto lint = xmllint(path, (sourceDir() / "schema" / "sbrt-1.0.xsd").string());
    EXPECT_EQ(lint.status, 0) << lint.output;
    auto v = validateGml(path, schemaPaths());
    EXPECT_TRUE(v.ok()) << (v.messages.empty() ? "" : v.messages.front());
    EXPECT_TRUE(v.isSbrt);
}

TEST_P(GmlSchema, ModelWithoutIntervalsIsValid) {
    auto path = m_dir / "empty.gml";
    writeGml(patternGrid(3, 2, 1), path, encodingOptions(GetParam()));
    auto lint = xmllint(path, kAdeSchemaUrl);
    EXPECT_EQ(lint.status, 0) << lint.output;
}

TEST_P(GmlSchema, SyntheticVoxelModelIsValid) {
    test::LayeredSpec spec;
    spec.nx = 12;
    spec.ny = 10;
    spec.nz = 40;
    spec.nodata = 255;
    auto path = m_dir / "voxels.gml";
    writeGml(buildStacks(test::makeLayeredVolume(spec)), path, encodingOptions(GetParam(), 5));
    auto lint = xmllint(path, kAdeSchemaUrl);
    EXPECT_EQ(lint.status, 0) << lint.output;
    EXPECT_TRUE(validateGml(path, schemaPaths()).ok());
}

INSTANTIATE_TEST_SUITE_P(Encodings, GmlSchema,
                         ::testing::Values(GmlEncoding::Standard, GmlEncoding::Compact),
                         [](const auto& param) {
                             return std::string(gmlEncodingName(param.param));
                         });

TEST(GmlSchemaStandard, IsPlainCisWithoutOurSchema) {
    TempDir dir("gml_schema");
    auto path = dir / "standard.gml";
    writeGml(richGrid(), path, encodingOptions(GmlEncoding::Standard));
    auto lint = xmllint(path, (ogcDir() / "schemas.opengis.net/cis/1.1/gml/cisAll.xsd").string());
    EXPECT_EQ(lint.status, 0) << lint.output;
    const std::string text = test::readFile(path);
    EXPECT_NE(text.find("<cis:GeneralGridCoverage"), std::string::npos);
    EXPECT_EQ(text.find("<sbrt:Stack"), text.find("<sbrt:StackModel"))
        << "outside cis:Metadata the standard encoding uses CIS elements only";
}

TEST(GmlSchemaStandard, CompactNeedsOurSchema) {
    TempDir dir("gml_schema");
    auto path = dir / "compact.gml";
    writeGml(richGrid(), path, encodingOptions(GmlEncoding::Compact));
    auto lint = xmllint(path, (ogcDir() / "schemas.opengis.net/cis/1.1/gml/cisAll.xsd").string());
    EXPECT_NE(lint.status, 0) << "cisAll.xsd alone cannot know sbrt:StackCoverage";
}

TEST(GmlSchemaExamples, OfficialCisExamplesAgreeWithXmllint) {
    const auto examples = ogcDir() / "examples" / "cis" / "1.1" / "gml";
    ASSERT_TRUE(std::filesystem::exists(examples)) << examples;
    const auto schemas = schemaPaths();
    int valid = 0, invalid = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(examples)) {
        if (entry.path().extension() != ".xml")
            continue;
        SCOPED_TRACE(entry.path().string());
        const auto lint = xmllint(entry.path(), kAdeSchemaUrl);
        const auto v = validateGml(entry.path(), schemas);
        EXPECT_FALSE(v.isSbrt);
        EXPECT_EQ(v.schemaValid, lint.status == 0) << lint.output;
        EXPECT_EQ(v.ok(), lint.status == 0);
        (lint.status == 0 ? valid : invalid)++;
        if (!v.schemaValid) {
            EXPECT_FALSE(v.messages.empty());
        }
    }
    // As checked by hand with xmllint: 21 of the 23 examples are valid; 70_2D_interpolation
    // (lower-case interpolationRestriction) and the GMLCOV 1.0 exampleGridCoverage are not.
    EXPECT_EQ(valid, 21);
    EXPECT_EQ(invalid, 2);
}

TEST(GmlSchemaFind, ExplicitFolderWithoutSchemasFailsClearly) {
    TempDir dir("gml_schema");
    GmlSchemaSearch search;
    search.ogcSchemaDir = dir.path();
    try {
        (void)findGmlSchemas(search);
        ADD_FAILURE() << "found schemas in an empty folder";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find((dir.path() / "catalog.xml").string()),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("STRATA_OGC_SCHEMAS"), std::string::npos);
    }
}

TEST(GmlSchemaFind, DefaultSearchFindsThisCheckout) {
    const auto paths = findGmlSchemas();
    EXPECT_TRUE(std::filesystem::exists(paths.ogcCatalog)) << paths.ogcCatalog;
    EXPECT_EQ(paths.adeSchema.filename(), "sbrt-1.0.xsd");
}

TEST(GmlValidate, SchemaInvalidDocumentIsReported) {
    TempDir dir("gml_schema");
    auto path = dir / "bad.gml";
    writeGml(patternGrid(3, 3), path, encodingOptions(GmlEncoding::Compact));
    // Well-formed XML, still readable as stacks, but sbrt:Grid dx must be a double.
    editFile(path, "<sbrt:Grid ", "<sbrt:Grid bogus=\"1\" ");
    auto v = validateGml(path, schemaPaths());
    EXPECT_FALSE(v.schemaValid);
    EXPECT_TRUE(v.consistent) << "readGml does not need the unknown attribute";
    EXPECT_FALSE(v.ok());
    ASSERT_FALSE(v.messages.empty());
    EXPECT_NE(v.messages.front().find(path.string() + ":"), std::string::npos)
        << v.messages.front();
    EXPECT_NE(v.messages.front().find("bogus"), std::string::npos) << v.messages.front();
    EXPECT_EQ(xmllint(path, kAdeSchemaUrl).status, 3);
}

TEST(GmlValidate, InconsistentButSchemaValidDocumentIsReported) {
    TempDir dir("gml_schema");
    auto path = dir / "count.gml";
    writeGml(patternGrid(3, 3), path, encodingOptions(GmlEncoding::Compact));
    editFile(path, "intervals=\"", "intervals=\"1");
    auto v = validateGml(path, schemaPaths());
    EXPECT_TRUE(v.schemaValid);
    EXPECT_FALSE(v.consistent);
    EXPECT_FALSE(v.ok());
    ASSERT_FALSE(v.messages.empty());
    EXPECT_NE(v.messages.back().find("declares"), std::string::npos) << v.messages.back();
}

} // namespace
} // namespace strata::io
