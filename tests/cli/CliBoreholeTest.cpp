// Borehole logs and layer models through the command line, on real and bundled files.

#include "CliTestUtil.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

using namespace strata;
using namespace strata::test;

namespace {
std::filesystem::path realData(const std::string& folder) {
    auto dir = sourceDir() / ".." / "shared" / "data" / "real" / folder;
    if (!std::filesystem::exists(dir))
        ADD_FAILURE() << "the real test data is missing: expected " << dir
                      << " (the shared/ folder beside the checkout)";
    return dir;
}
} // namespace

TEST(CliBoreholeTest, realAgsFileConvertsWithDefaultOptions) {
    TempDir dir("cli_ags");
    auto ags = realData("ags4_london_east_india_dock") / "east_india_dock.ags";
    auto r = strataCli("convert -q " + q(ags) + " " + q(dir / "m.nc") + " --cell 10");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The real file has holes sharing a cell: a warning naming them, never an error.
    EXPECT_NE(r.err.find("share grid cell"), std::string::npos) << r.err;
    auto g = io::readStackNetcdf(dir / "m.nc");
    EXPECT_EQ(g.grid().srs, "EPSG:27700");
    EXPECT_FALSE(g.cellFlags().empty());
    // Ground level 5.25-6.10 m and holes to 30 m: the model spans that.
    EXPECT_NEAR(g.zBase() + g.maxTop(), 6.1, 0.01);
    EXPECT_LT(g.zBase(), 5.25 - 29.0);
}

TEST(CliBoreholeTest, reportGivesLoocvErrorAndTimePerInterpolatorAndHorizon) {
    TempDir dir("cli_report");
    auto r = strataCli("convert -q " + q(sourceDir() / "samples" / "boreholes" / "collars.csv") + " " +
                       q(dir / "m.nc") + " --intervals " +
                       q(sourceDir() / "samples" / "boreholes" / "intervals.csv") +
                       " --cell 200 --interp kriging --interp idw --interp nearest --report"
                       " --report-json " + q(dir / "r.json"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("rmse_m"), std::string::npos) << r.out;
    auto j = nlohmann::json::parse(readFile(dir / "r.json"));
    ASSERT_TRUE(j.is_array());
    std::set<std::string> kinds;
    for (const auto& rec : j) {
        kinds.insert(rec.at("interpolator").get<std::string>());
        EXPECT_GE(rec.at("rmse_m").get<double>(), 0.0);
        EXPECT_GE(rec.at("max_m").get<double>(), rec.at("rmse_m").get<double>());
        EXPECT_GE(rec.at("seconds").get<double>(), 0.0);
    }
    EXPECT_EQ(kinds, (std::set<std::string>{"kriging", "idw", "nearest"}));
}

TEST(CliBoreholeTest, strictOrderTurnsContradictionsIntoAnError) {
    TempDir dir("cli_strict");
    writeFile(dir / "logs.csv", "id,x,y,z,from,to,unit\n"
                                "A,0,0,10,0,2,sand\nA,0,0,10,2,5,clay\n"
                                "B,50,0,10,0,3,clay\nB,50,0,10,3,6,sand\n"
                                "C,0,50,10,0,1,sand\nC,0,50,10,1,4,clay\n");
    auto loose = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc") + " --cell 10");
    EXPECT_EQ(loose.exitCode, 0) << loose.err;
    EXPECT_NE(loose.err.find("warning"), std::string::npos) << loose.err;
    EXPECT_NE(loose.err.find("B"), std::string::npos) << loose.err;
    auto strict = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "s.nc") +
                            " --cell 10 --strict-order");
    EXPECT_EQ(strict.exitCode, 1);
    EXPECT_FALSE(std::filesystem::exists(dir / "s.nc"));
}

TEST(CliBoreholeTest, overlappingIntervalsNameTheHoleAndDepths) {
    TempDir dir("cli_overlap");
    writeFile(dir / "logs.csv", "id,x,y,z,from,to,unit\nA,0,0,10,0,3,sand\nA,0,0,10,2,5,clay\n");
    auto r = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("logs.csv:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("A"), std::string::npos) << r.err;
}

TEST(CliBoreholeTest, layerModelNetcdfBecomesStacks) {
    TempDir dir("cli_layers");
    auto nc = realData("regis_layer_model_noord_holland") / "small_model.nc";
    auto r = strataCli("convert -q " + q(nc) + " " + q(dir / "m.nc") + " --unit-legend " +
                       q(realData("regis_layer_model_noord_holland") / "regis_ii_unit_names.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto g = io::readStackNetcdf(dir / "m.nc");
    EXPECT_EQ(g.cellCount(), 6u);
    // 20 of the 136 units have thickness; zero-thickness units vanish.
    EXPECT_LE(g.maxStackSize(), 21u);
    EXPECT_GE(g.maxStackSize(), 20u);
}
