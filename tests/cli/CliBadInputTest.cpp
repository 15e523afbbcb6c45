// Bad input through the command line: a clear message naming the file, a non-zero exit, and
// nothing on disk lost.

#include "CliTestUtil.hpp"

#include "support/GeotopFile.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {
void makeModel(const TempDir& dir) {
    LayeredSpec s;
    s.nx = 6, s.ny = 5, s.nz = 12;
    s.type = VoxelType::Int8;
    s.nodata = -127;
    writeGeotopFile(makeLayeredVolume(s), dir / "geotop.nc");
}

std::size_t leftovers(const TempDir& dir) {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
        n += e.path().filename().string().find(".tmp") != std::string::npos;
    return n;
}
} // namespace

TEST(CliBadInputTest, missingInputIsNamed) {
    TempDir dir("bad_missing");
    auto r = strataCli("convert " + q(dir / "nope.nc") + " " + q(dir / "out.nc"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("nope.nc"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.nc"));
}

TEST(CliBadInputTest, textFileNamedNcIsRejectedAndOldOutputKept) {
    TempDir dir("bad_text");
    writeFile(dir / "fake.nc", "this is not netcdf\n");
    writeFile(dir / "out.nc", "precious");
    auto r = strataCli("convert " + q(dir / "fake.nc") + " " + q(dir / "out.nc"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("fake.nc"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("strata convert: error:"), std::string::npos) << r.err;
    EXPECT_EQ(readFile(dir / "out.nc"), "precious");
    EXPECT_EQ(leftovers(dir), 0u);
}

TEST(CliBadInputTest, truncatedInputFailsCleanly) {
    TempDir dir("bad_trunc");
    makeModel(dir);
    auto bytes = readFile(dir / "geotop.nc");
    writeFile(dir / "half.nc", bytes.substr(0, bytes.size() / 2));
    auto r = strataCli("convert " + q(dir / "half.nc") + " " + q(dir / "out.nc"));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("half.nc"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.nc"));
}

TEST(CliBadInputTest, unknownExtensionAndFormatAreErrors) {
    TempDir dir("bad_ext");
    makeModel(dir);
    auto r = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "out.xyz"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("out.xyz"), std::string::npos) << r.err;
    // An unknown format name is a usage error (exit 2) like every other bad option.
    auto f = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "o.nc") + " --format shapefile");
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_NE(f.err.find("shapefile"), std::string::npos) << f.err;
    EXPECT_NE(f.err.find("stacks"), std::string::npos) << f.err; // the accepted names
    auto i = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "o.nc") +
                       " --input-format netcdf");
    EXPECT_EQ(i.exitCode, 2);
    EXPECT_NE(i.err.find("netcdf"), std::string::npos) << i.err;
    EXPECT_EQ(strataCli("info " + q(dir / "geotop.nc") + " --input-format netcdf").exitCode, 2);
}

TEST(CliBadInputTest, unwritableOutputFolderIsAnError) {
    TempDir dir("bad_out");
    makeModel(dir);
    auto r = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "no_such_dir" / "out.nc"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no_such_dir"), std::string::npos) << r.err;
}

TEST(CliBadInputTest, wrongVariableIsNamed) {
    TempDir dir("bad_var");
    makeModel(dir);
    auto r = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "o.nc") + " --var strat");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("strat"), std::string::npos) << r.err;
}

TEST(CliBadInputTest, badPointsAreReportedWithLine) {
    TempDir dir("bad_points");
    makeModel(dir);
    ASSERT_EQ(strataCli("convert -q " + q(dir / "geotop.nc") + " " + q(dir / "s.nc")).exitCode, 0);
    writeFile(dir / "p.csv", "x,y,z\n100000,450000,-40\n100000,abc,-40\n");
    auto r = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "p.csv"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("p.csv:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'abc'"), std::string::npos) << r.err;
    writeFile(dir / "h.csv", "east,north,z\n1,2,3\n");
    auto h = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "h.csv"));
    EXPECT_EQ(h.exitCode, 1);
    EXPECT_NE(h.err.find("h.csv:1"), std::string::npos) << h.err;
    writeFile(dir / "nan.csv", "x,y,z\nnan,1,2\n");
    EXPECT_EQ(strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "nan.csv")).exitCode, 1);
    // A failed sample run leaves an existing --out untouched.
    writeFile(dir / "keep.csv", "old");
    EXPECT_EQ(strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "p.csv") + " --out " +
                     q(dir / "keep.csv")).exitCode, 1);
    EXPECT_EQ(readFile(dir / "keep.csv"), "old");
}

TEST(CliBadInputTest, badUsageExitsTwo) {
    TempDir dir("bad_usage");
    makeModel(dir);
    EXPECT_EQ(strataCli("convert " + q(dir / "geotop.nc")).exitCode, 2);
    EXPECT_EQ(strataCli("convert " + q(dir / "geotop.nc") + " o.nc --deflate 12").exitCode, 2);
    EXPECT_EQ(strataCli("sample " + q(dir / "geotop.nc")).exitCode, 2);
}
