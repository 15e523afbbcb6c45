// SBRT-GML through the command line: convert both ways, validate offline, xmllint agrees.

#include "CliTestUtil.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"
#include "support/GeotopFile.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {
std::filesystem::path ogcSchemas() {
    auto dir = sourceDir() / ".." / "shared" / "ogc-schemas";
    if (!std::filesystem::exists(dir / "catalog.xml"))
        ADD_FAILURE() << "the offline OGC schemas are missing: expected " << dir
                      << "/catalog.xml (the shared/ folder beside the checkout)";
    return dir;
}

void makeModel(const TempDir& dir) {
    LayeredSpec s;
    s.nx = 17, s.ny = 13, s.nz = 40;
    s.type = VoxelType::Int8;
    s.nodata = -127;
    writeGeotopFile(makeLayeredVolume(s), dir / "geotop.nc");
    ASSERT_EQ(strataCli("convert -q " + q(dir / "geotop.nc") + " " + q(dir / "stacks.nc")).exitCode, 0);
}
} // namespace

TEST(CliGmlTest, bothEncodingsRoundTripAndValidate) {
    TempDir dir("cli_gml");
    makeModel(dir);
    auto schemas = ogcSchemas();
    for (std::string enc : {"compact", "standard"}) {
        auto gml = dir / ("m_" + enc + ".gml");
        auto r = strataCli("convert -q " + q(dir / "stacks.nc") + " " + q(gml) + " --gml-encoding " +
                           enc + " --tile 5");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        auto v = strataCli("validate " + q(gml) + " --ogc-schemas " + q(schemas));
        EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
        EXPECT_NE(v.out.find("valid SBRT-GML"), std::string::npos) << v.out;
        // xmllint itself, offline, with both catalogs, agrees.
        auto lint = runCommand("XML_CATALOG_FILES=" + shellQuote((schemas / "catalog.xml").string() +
                               " " + (sourceDir() / "schema" / "catalog.xml").string()) +
                               " xmllint --nonet --noout --schema " +
                               q(sourceDir() / "schema" / "sbrt-1.0.xsd") + " " + q(gml));
        EXPECT_EQ(lint.exitCode, 0) << lint.err;
        auto back = dir / ("back_" + enc + ".nc");
        ASSERT_EQ(strataCli("convert -q " + q(gml) + " " + q(back)).exitCode, 0);
        EXPECT_EQ(io::readStackNetcdf(back), io::readStackNetcdf(dir / "stacks.nc")) << enc;
        auto info = strataCli("info --json " + q(gml));
        EXPECT_EQ(info.exitCode, 0) << info.err;
    }
}

TEST(CliGmlTest, invalidDocumentsFailValidation) {
    TempDir dir("cli_gml_bad");
    makeModel(dir);
    ASSERT_EQ(strataCli("convert -q " + q(dir / "stacks.nc") + " " + q(dir / "m.gml")).exitCode, 0);
    auto text = readFile(dir / "m.gml");
    auto cut = text.substr(0, text.size() / 2);
    writeFile(dir / "cut.gml", cut);
    auto v = strataCli("validate " + q(dir / "cut.gml") + " --ogc-schemas " + q(ogcSchemas()));
    EXPECT_EQ(v.exitCode, 1);
    EXPECT_NE(v.out.find("cut.gml:"), std::string::npos) << v.out << v.err;
    auto c = strataCli("convert " + q(dir / "cut.gml") + " " + q(dir / "x.nc"));
    EXPECT_EQ(c.exitCode, 1);
    EXPECT_NE(c.err.find("cut.gml:"), std::string::npos) << c.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.nc"));
}

TEST(CliGmlTest, validateRefusesAFileOfAnotherFormatSayingHowToConvertIt) {
    TempDir dir("cli_gml_other");
    makeModel(dir);
    auto v = strataCli("validate " + q(dir / "stacks.nc"));
    EXPECT_EQ(v.exitCode, 1);
    EXPECT_NE(v.err.find("stacks.nc: validate checks GML documents, not '.nc' files (formats "
                         "stacks, voxels, layers, quadstack); convert it to .gml first"),
              std::string::npos)
        << v.err;
}
