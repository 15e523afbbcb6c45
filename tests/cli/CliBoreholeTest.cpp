// Borehole logs and layer models through the command line, on real and bundled files.

#include "CliTestUtil.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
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

TEST(CliBoreholeTest, realBroXmlRegistrationConvertsLikeAnyBoreholeFile) {
    TempDir dir("cli_bro");
    auto xml = realData("bro_xml_bhrgt_geost") / "bhrgt_wiertsema.xml";
    auto r = strataCli("convert -q " + q(xml) + " " + q(dir / "model.nc") + " --cell 10");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto g = io::readStackNetcdf(dir / "model.nc");
    EXPECT_EQ(g.grid().srs, "EPSG:28992");
    // Surface 37.74 m NAP, final depth 2.20 m; the four soil names become materials.
    EXPECT_NEAR(g.zBase() + g.maxTop(), 37.74, 0.01);
    EXPECT_NEAR(g.zBase(), 37.74 - 2.20, 0.01);
    for (const char* soil : {"zwakZandigSilt", "zwakZandigGrind", "klei", "zand"})
        EXPECT_TRUE(g.materials().findByCode(soil)) << soil;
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
    auto report = nlohmann::json::parse(readFile(dir / "r.json"));
    EXPECT_TRUE(report.at("read_notes").is_object());
    const auto& j = report.at("cross_validation");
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

// The real site through the command line: auto's report names per horizon the kind and the
// method it took (universal kriging for the ground, the elevation of the made ground's base),
// --horizons elevation and --interp universal-kriging are accepted, a misspelt one is not.
TEST(CliBoreholeTest, autoReportNamesTheKindAndMethodOfEveryHorizon) {
    TempDir dir("cli_auto");
    auto ags = realData("ags4_london_east_india_dock") / "east_india_dock.ags";
    auto r = strataCli("convert -q " + q(ags) + " " + q(dir / "m.nc") +
                       " --cell 10 --interp auto --interp universal-kriging --horizons elevation"
                       " --report-json " +
                       q(dir / "r.json"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto j = nlohmann::json::parse(readFile(dir / "r.json")).at("cross_validation");
    std::map<std::string, nlohmann::json> autoRows;
    std::size_t uk = 0;
    for (const auto& rec : j) {
        if (rec.at("interpolator") == "auto")
            autoRows[rec.at("horizon").get<std::string>()] = rec;
        else
            uk += rec.at("interpolator") == "universal-kriging";
    }
    EXPECT_EQ(autoRows.size(), 15u);
    EXPECT_EQ(uk, 15u);
    EXPECT_EQ(autoRows.at("top").at("chosen"), "universal-kriging");
    EXPECT_EQ(autoRows.at("base:509").at("method"), "elevation");
    EXPECT_TRUE(io::readStackNetcdf(dir / "m.nc").cellCount() > 0);
    auto bad = strataCli("convert -q " + q(ags) + " " + q(dir / "n.nc") + " --horizons height");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--horizons"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "n.nc"));
}

// The interpolators' parameters reach the model: a higher IDW power, fewer neighbours or a
// search radius change the leave-one-out errors; bad values are refused with a readable message
// before anything is read or written.
TEST(CliBoreholeTest, interpolatorParametersChangeTheReport) {
    TempDir dir("cli_params");
    auto base = "convert -q " + q(sourceDir() / "samples" / "boreholes" / "collars.csv") + " " +
                q(dir / "m.nc") + " --intervals " +
                q(sourceDir() / "samples" / "boreholes" / "intervals.csv") + " --cell 200 ";
    auto topRmse = [&](const std::string& extra) {
        auto r = strataCli(base + extra + " --report-json " + q(dir / "r.json"));
        EXPECT_EQ(r.exitCode, 0) << extra << "\n" << r.err;
        auto report = nlohmann::json::parse(readFile(dir / "r.json"));
        for (const auto& rec : report.at("cross_validation"))
            if (rec.at("horizon") == "top")
                return rec.at("rmse_m").get<double>();
        ADD_FAILURE() << "no top record: " << extra;
        return -1.0;
    };
    double idw = topRmse("--interp idw");
    EXPECT_EQ(topRmse("--interp idw --idw-power 2 --neighbours 12"), idw); // the defaults
    EXPECT_NE(topRmse("--interp idw --idw-power 4"), idw);
    EXPECT_NE(topRmse("--interp idw --neighbours 3"), idw);
    EXPECT_NE(topRmse("--interp idw --search-radius 400"), idw);
    double kriging = topRmse("--interp kriging");
    EXPECT_NE(topRmse("--interp kriging --variogram exponential") +
                  topRmse("--interp kriging --variogram spherical"),
              2.0 * kriging); // auto picks one of the two: the other differs
    EXPECT_NE(topRmse("--interp universal-kriging --drift-neighbours 6"),
              topRmse("--interp universal-kriging"));
    for (auto [bad, message] : {std::pair{"--idw-power 0", "--idw-power: must be > 0, got 0"},
                                {"--cell abc", "--cell: must be a number > 0, got 'abc'"},
                                {"--search-radius -5", "--search-radius: must be >= 0, got -5"},
                                {"--variogram gaussian", "--variogram"}}) {
        auto r = strataCli(base + bad);
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    }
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

TEST(CliBoreholeTest, overlappingIntervalsAreRepairedWithAWarningAndRefusedWhenStrict) {
    TempDir dir("cli_overlap");
    writeFile(dir / "logs.csv", "id,x,y,z,from,to,unit\nA,0,0,10,0,3,sand\nA,0,0,10,2,5,clay\n");
    auto r = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string warning = "strata convert: warning: " + (dir / "logs.csv").string() +
                                ":3: borehole 'A': interval 2-5 m overlaps interval 0-3 m";
    EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 overlap"), std::string::npos) << r.err; // the summary line
    auto strict = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "s.nc") + " --strict");
    EXPECT_EQ(strict.exitCode, 1);
    EXPECT_NE(strict.err.find("strata convert: error: " + (dir / "logs.csv").string() +
                              ":3: borehole 'A': interval 2-5 m overlaps interval 0-3 m"),
              std::string::npos)
        << strict.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.nc"));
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

TEST(CliBoreholeTest, latLongCollarsAreReprojectedToTheGridSrs) {
    TempDir dir("cli_gridsrs");
    // Three holes near Utrecht (5.1 E, 52.1 N): UTM zone 31N.
    writeFile(dir / "logs.csv", "id,lat,lon,z,from,to,unit\n"
                                "A,52.100,5.100,2,0,4,sand\nA,52.100,5.100,2,4,9,clay\n"
                                "B,52.101,5.102,3,0,5,sand\nB,52.101,5.102,3,5,8,clay\n"
                                "C,52.102,5.100,1,0,3,sand\nC,52.102,5.100,1,3,7,clay\n");
    auto r = strataCli("convert -q " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                       " --cell 25 --grid-srs EPSG:32631");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto g = io::readStackNetcdf(dir / "m.nc");
    EXPECT_EQ(g.grid().srs, "EPSG:32631");
    // 5.1 E is 2.1 degrees east of zone 31's central meridian (3 E): at 52.1 N that is
    // 2.1 x 111.3 km x cos 52.1 = 144 km east of the false easting of 500 km.
    EXPECT_NEAR(g.grid().x0, 643700.0, 1000.0);
    EXPECT_NEAR(g.grid().y0, 5774000.0, 3000.0);
    // About 140 m across: a handful of 25 m cells, not a degree-sized grid.
    EXPECT_LT(g.grid().nx, 20u);
    // RD New, the Dutch grid: 5.1 E, 52.1 N is x 135321 m, y 456900 m (PROJ).
    auto rd = strataCli("convert -q " + q(dir / "logs.csv") + " " + q(dir / "rd.nc") +
                        " --cell 25 --grid-srs EPSG:28992");
    ASSERT_EQ(rd.exitCode, 0) << rd.err;
    auto h = io::readStackNetcdf(dir / "rd.nc");
    EXPECT_EQ(h.grid().srs, "EPSG:28992");
    EXPECT_NEAR(h.grid().x0, 135321.0, 100.0);
    EXPECT_NEAR(h.grid().y0, 456900.0, 100.0);
    auto bad = strataCli("convert -q " + q(dir / "logs.csv") + " " + q(dir / "x.nc") +
                         " --grid-srs EPSG:27700");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("27700"), std::string::npos) << bad.err;
}

TEST(CliBoreholeTest, demGivesTheTopSurfaceAwayFromTheHoles) {
    TempDir dir("cli_dem");
    writeFile(dir / "logs.csv", "id,x,y,z,from,to,unit\n"
                                "A,10,10,5,0,4,sand\nA,10,10,5,4,9,clay\n"
                                "B,90,90,5,0,5,sand\nB,90,90,5,5,8,clay\n");
    // A DEM at 7 m everywhere over 0-100 m.
    std::string asc = "ncols 10\nnrows 10\nxllcorner 0\nyllcorner 0\ncellsize 10\n";
    for (int row = 0; row < 10; ++row) asc += "7 7 7 7 7 7 7 7 7 7\n";
    writeFile(dir / "dem.asc", asc);
    auto r = strataCli("convert -q " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                       " --cell 10 --margin 0 --dem " + q(dir / "dem.asc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto g = io::readStackNetcdf(dir / "m.nc");
    // A cell far from both holes hangs from the DEM; the holes' cells from their collars.
    auto mid = g.stackAt(50, 45);
    ASSERT_TRUE(mid && mid->size() > 0);
    EXPECT_NEAR(g.zBase() + mid->top[mid->size() - 1], 7.0, 1e-3);
    auto a = g.stackAt(10, 10);
    ASSERT_TRUE(a && a->size() > 0);
    EXPECT_NEAR(g.zBase() + a->top[a->size() - 1], 5.0, 1e-3);
}

// The strat-column file goes through the shared CSV reader: a BOM, CRLF, blank lines, '#'
// comments and extra columns (a name after the code) read like a plain one-code-a-line file.
TEST(CliBoreholeTest, stratColumnFileReadsLikeCsv) {
    TempDir dir("cli_strat_column");
    const auto samples = sourceDir() / "samples" / "boreholes";
    const std::string units[] = {"AAOP", "NAWO", "NAWA", "NASC", "NAZA2",
                                 "NIHO", "BXWI", "KR",   "OEC"};
    std::string plain, crlf = "\xEF\xBB\xBF# unit,name\r\n\r\n";
    for (const auto& u : units) {
        plain += u + "\n";
        crlf += u + ",\"the " + u + " unit, as named\"\r\n";
    }
    writeFile(dir / "plain.txt", plain);
    writeFile(dir / "crlf.csv", crlf);
    auto run = [&](const char* column, const char* out) {
        return strataCli("convert -q " + q(samples / "collars.csv") + " " + q(dir / out) +
                         " --intervals " + q(samples / "intervals.csv") + " --cell 400" +
                         " --strat-column " + q(dir / column));
    };
    auto a = run("plain.txt", "a.nc");
    ASSERT_EQ(a.exitCode, 0) << a.err;
    auto b = run("crlf.csv", "b.nc");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(io::readStackNetcdf(dir / "a.nc"), io::readStackNetcdf(dir / "b.nc"));
    writeFile(dir / "empty.csv", "# nothing\r\n\r\n");
    auto e = run("empty.csv", "e.nc");
    EXPECT_EQ(e.exitCode, 1);
    EXPECT_NE(e.err.find("lists no unit"), std::string::npos) << e.err;
}
