// Borehole files as users have them, through the command line: repairs reported and refused
// under --strict, several inputs and directories, DEM checks (SRS, coverage, ground levels).

#include "CliTestUtil.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

using namespace strata;
using namespace strata::test;

namespace {

/// An AGS 4 file with the quirks of a real ground investigation: a 0.1 m overlap between
/// the logged core and a driller's description, a hole without coordinates, an empty
/// LOCA_GREF.
const std::string kQuirkyAgs =
    "\"GROUP\",\"LOCA\"\r\n"
    "\"HEADING\",\"LOCA_ID\",\"LOCA_NATE\",\"LOCA_NATN\",\"LOCA_GL\",\"LOCA_GREF\"\r\n"
    "\"UNIT\",\"\",\"m\",\"m\",\"m\",\"\"\r\n"
    "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"2DP\",\"X\"\r\n"
    "\"DATA\",\"BH1\",\"450000\",\"200000\",\"12.5\",\"\"\r\n"
    "\"DATA\",\"BH2\",\"450040\",\"200030\",\"12.0\",\"\"\r\n"
    "\"DATA\",\"TP9\",\"\",\"\",\"\",\"\"\r\n"
    "\r\n"
    "\"GROUP\",\"GEOL\"\r\n"
    "\"HEADING\",\"LOCA_ID\",\"GEOL_TOP\",\"GEOL_BASE\",\"GEOL_LEG\"\r\n"
    "\"UNIT\",\"\",\"m\",\"m\",\"\"\r\n"
    "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"PA\"\r\n"
    "\"DATA\",\"BH1\",\"0\",\"19.97\",\"CLAY\"\r\n"
    "\"DATA\",\"BH1\",\"19.97\",\"20.10\",\"SAND\"\r\n"
    "\"DATA\",\"BH1\",\"20.00\",\"23.00\",\"GRAVEL\"\r\n"
    "\"DATA\",\"BH2\",\"0\",\"18\",\"CLAY\"\r\n"
    "\"DATA\",\"BH2\",\"18\",\"25\",\"GRAVEL\"\r\n"
    "\"DATA\",\"TP9\",\"0\",\"1\",\"CLAY\"\r\n";

TEST(CliBoreholeQuirks, realQuirksConvertWithRepairsReportedAndRefusedWhenStrict) {
    TempDir dir("cli_quirks");
    writeFile(dir / "site.ags", kQuirkyAgs);
    auto r = strataCli("convert " + q(dir / "site.ags") + " " + q(dir / "m.nc") +
                       " --cell 10 --report-json " + q(dir / "r.json"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string file = (dir / "site.ags").string();
    EXPECT_NE(r.err.find("warning: " + file + ":15: borehole 'BH1': interval 20-23 m overlaps "
                         "interval 19.97-20.1 m"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("warning: " + file + ":7: borehole 'TP9' has no coordinates"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("note: " + file + ": LOCA_GREF is empty or absent"), std::string::npos)
        << r.err;
    auto report = nlohmann::json::parse(readFile(dir / "r.json"));
    EXPECT_EQ(report.at("read_notes").at("overlap"), 1);
    EXPECT_EQ(report.at("read_notes").at("missing-position"), 1);
    EXPECT_EQ(report.at("read_notes").at("assumed-srs"), 1);
    EXPECT_EQ(io::readStackNetcdf(dir / "m.nc").grid().srs, "EPSG:27700");

    auto strict = strataCli("convert " + q(dir / "site.ags") + " " + q(dir / "s.nc") +
                            " --cell 10 --strict");
    EXPECT_EQ(strict.exitCode, 1);
    EXPECT_NE(strict.err.find("error: " + file + ":7: borehole 'TP9' has no coordinates"),
              std::string::npos)
        << strict.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.nc"));
}

TEST(CliBoreholeQuirks, severalFilesAndADirectoryMakeOneModel) {
    TempDir dir("cli_multi");
    std::filesystem::create_directories(dir / "bro");
    writeFile(dir / "a.csv", "id,x,y,z,from,to,unit\nA,0,0,5,0,3,sand\nA,0,0,5,3,9,clay\n");
    writeFile(dir / "bro" / "b.csv", "id,x,y,z,from,to,unit\nB,100,0,5,0,4,sand\nB,100,0,5,4,8,clay\n");
    writeFile(dir / "bro" / "c.csv", "id,x,y,z,from,to,unit\nC,50,80,5,0,2,sand\nC,50,80,5,2,7,clay\n");
    auto r = strataCli("convert " + q(dir / "a.csv") + " " + q(dir / "bro") + " " +
                       q(dir / "m.nc") + " --cell 10");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto g = io::readStackNetcdf(dir / "m.nc");
    std::size_t flagged = 0;
    for (auto f : g.cellFlags()) flagged += f != 0;
    EXPECT_EQ(flagged, 3u); // all three holes are in the model
    writeFile(dir / "bro" / "d.csv", "id,x,y,z,from,to,unit\nA,0,0,5,0,4,sand\n");
    auto dup = strataCli("convert " + q(dir / "a.csv") + " " + q(dir / "bro") + " " +
                         q(dir / "n.nc") + " --cell 10");
    EXPECT_EQ(dup.exitCode, 1);
    EXPECT_NE(dup.err.find("borehole 'A' is also in " + (dir / "a.csv").string()),
              std::string::npos)
        << dup.err;
    auto missing = strataCli("convert " + q(dir / "a.csv") + " " + q(dir / "nothere.csv") + " " +
                             q(dir / "n.nc"));
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("nothere.csv"), std::string::npos) << missing.err;
}

TEST(CliBoreholeQuirks, theBundledCollarsAndIntervalsDirectoryConvertsAsThePair) {
    // samples/boreholes: collars.csv and intervals.csv, as exports split them.
    TempDir dir("cli_pair_dir");
    const auto samples = sourceDir() / "samples" / "boreholes";
    auto d = strataCli("convert " + q(samples) + " " + q(dir / "d.nc") + " --cell 200");
    ASSERT_EQ(d.exitCode, 0) << d.err;
    auto p = strataCli("convert " + q(samples / "collars.csv") + " " + q(dir / "p.nc") +
                       " --intervals " + q(samples / "intervals.csv") + " --cell 200");
    ASSERT_EQ(p.exitCode, 0) << p.err;
    EXPECT_EQ(io::readStackNetcdf(dir / "d.nc"), io::readStackNetcdf(dir / "p.nc"));
}

TEST(CliBoreholeQuirks, geostTableWithFloatNoiseConvertsAsExported) {
    // geost's layout with a GeoTOP unit column; a depth written as 26.189999999999998.
    TempDir dir("cli_geost");
    writeFile(dir / "geost.csv",
              ",nr,x,y,surface,end,top,bottom,lith,strat_2003\n"
              "0,B1,150000,450000,1.2,-30,0,26.19,K,NAWA\n"
              "1,B1,150000,450000,1.2,-30,26.189999999999998,31.2,Z,KR\n"
              "2,B2,150100,450050,0.8,-30,0,24.5,K,NAWA\n"
              "3,B2,150100,450050,0.8,-30,24.5,30.8,Z,KR\n");
    for (const char* strict : {"", " --strict"}) {
        auto r = strataCli("convert " + q(dir / "geost.csv") + " " + q(dir / "m.nc") +
                           " --cell 10 --srs EPSG:28992" + strict);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.err.find("unit codes read from column 'strat_2003'"), std::string::npos)
            << r.err;
        EXPECT_EQ(r.err.find("overlap"), std::string::npos) << r.err; // noise, not an overlap
    }
    auto g = io::readStackNetcdf(dir / "m.nc");
    std::set<std::string> names;
    for (const auto& m : g.materials().entries()) names.insert(m.code);
    EXPECT_TRUE(names.contains("NAWA") && names.contains("KR"));
    // The lithology instead, named on the command line.
    auto lith = strataCli("convert " + q(dir / "geost.csv") + " " + q(dir / "l.nc") +
                          " --cell 10 --columns unit=lith");
    ASSERT_EQ(lith.exitCode, 0) << lith.err;
    EXPECT_EQ(lith.err.find("strat_2003"), std::string::npos) << lith.err;
    auto bad = strataCli("convert " + q(dir / "geost.csv") + " " + q(dir / "x.nc") +
                         " --columns unit=colour");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("no column 'colour'"), std::string::npos) << bad.err;
}

TEST(CliBoreholeQuirks, wellTopsWithNineMillimetreOverlapsAreRepaired) {
    TempDir dir("cli_welltops");
    writeFile(dir / "tops.csv", "name,x,y,altitude,top,base,formation,md\n"
                                "W1,1000,2000,310,0,120.4,Ogallala,\n"
                                "W1,1000,2000,310,120.391,300,Pierre,\n"
                                "W2,1400,2300,305,0,110,Ogallala,\n"
                                "W2,1400,2300,305,109.991,290,Pierre,\n");
    auto r = strataCli("convert " + q(dir / "tops.csv") + " " + q(dir / "m.nc") + " --cell 50");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find(":3: borehole 'W1': interval 120.391-300 m overlaps interval "
                         "0-120.4 m"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("2 overlap"), std::string::npos) << r.err;
    auto strict = strataCli("convert " + q(dir / "tops.csv") + " " + q(dir / "s.nc") +
                            " --cell 50 --strict");
    EXPECT_EQ(strict.exitCode, 1);
    EXPECT_NE(strict.err.find("overlaps interval 0-120.4 m"), std::string::npos) << strict.err;
    // A tolerance of 1 cm takes them as noise.
    auto loose = strataCli("convert " + q(dir / "tops.csv") + " " + q(dir / "l.nc") +
                           " --cell 50 --strict --depth-tolerance 0.01");
    EXPECT_EQ(loose.exitCode, 0) << loose.err;
}

/// An ESRI ASCII DEM of n x n cells of 10 m from (x0, y0) at `height`, with a .prj naming
/// `srs` when it is not empty; `nodataRows` northern rows hold the nodata value.
void writeDem(const std::filesystem::path& path, double x0, double y0, int n, double height,
              const std::string& srs, int nodataRows = 0) {
    std::string asc = "ncols " + std::to_string(n) + "\nnrows " + std::to_string(n) +
                      "\nxllcorner " + std::to_string(x0) + "\nyllcorner " +
                      std::to_string(y0) + "\ncellsize 10\nnodata_value -32768\n";
    for (int row = 0; row < n; ++row) {
        for (int c = 0; c < n; ++c)
            asc += (row < nodataRows ? "-32768" : std::to_string(height)) + " ";
        asc += "\n";
    }
    writeFile(path, asc);
    if (!srs.empty()) {
        auto prj = path;
        writeFile(prj.replace_extension(".prj"), srs);
    }
}

const std::string kRdLogs = "id,x,y,z,from,to,unit,srs\n"
                            "A,150010,450010,5,0,4,sand,EPSG:28992\n"
                            "A,150010,450010,5,4,9,clay,EPSG:28992\n"
                            "B,150090,450090,,0,5,sand,EPSG:28992\n"
                            "B,150090,450090,,5,8,clay,EPSG:28992\n";

TEST(CliBoreholeQuirks, demFillsMissingGroundLevelsAndReportsItsCoverage) {
    TempDir dir("cli_dem_fill");
    writeFile(dir / "logs.csv", kRdLogs);
    // Without a DEM the hole without ground level is left out with a warning.
    auto noDem = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "a.nc") +
                           " --cell 10 --margin 0");
    ASSERT_EQ(noDem.exitCode, 0) << noDem.err;
    EXPECT_NE(noDem.err.find("borehole 'B' has no ground level"), std::string::npos) << noDem.err;
    // A DEM over 150000-150100 at 7 m whose northern 3 rows are nodata (-32768).
    writeDem(dir / "dem.asc", 150000, 450000, 10, 7.0, "EPSG:28992", 3);
    auto r = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                       " --cell 10 --margin 50 --dem " + q(dir / "dem.asc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // B at y = 450090 lies in the nodata rows: outside the DEM, left out. A's grid, 50 m
    // around it (149960-150060), has 6 of its 10 columns and rows on the DEM: 36 %.
    EXPECT_NE(r.err.find("borehole 'B' has no ground level and lies outside --dem"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("warning: --dem " + (dir / "dem.asc").string() +
                         " (EPSG:28992) covers 36.0 % of the model's 100 cells"),
              std::string::npos)
        << r.err;
    writeDem(dir / "full.asc", 150000, 450000, 10, 7.0, "EPSG:28992");
    auto full = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "f.nc") +
                          " --cell 10 --margin 0 --dem " + q(dir / "full.asc"));
    ASSERT_EQ(full.exitCode, 0) << full.err;
    EXPECT_NE(full.err.find("borehole 'B' has no ground level: taken from --dem"),
              std::string::npos)
        << full.err;
    EXPECT_NE(full.err.find("covers 100 % of the model's"), std::string::npos) << full.err;
    auto g = io::readStackNetcdf(dir / "f.nc");
    auto b = g.stackAt(150090, 450090);
    ASSERT_TRUE(b && b->size() > 0);
    EXPECT_NEAR(g.zBase() + b->top[b->size() - 1], 7.0, 1e-3);
}

TEST(CliBoreholeQuirks, demInAnotherSrsOrElsewhereIsAnError) {
    TempDir dir("cli_dem_srs");
    writeFile(dir / "logs.csv", kRdLogs);
    // Great Britain's national grid for boreholes in RD New: Strata cannot convert OSGB36.
    writeDem(dir / "gb.asc", 400000, 100000, 10, 30.0, "EPSG:27700");
    auto r = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                       " --cell 10 --dem " + q(dir / "gb.asc"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("the DEM is in EPSG:27700"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the boreholes in EPSG:28992"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.nc"));
    // Luxembourg in lat/long: converted from RD New, but it covers none of the model.
    writeDem(dir / "lux.asc", 6.0, 49.5, 10, 300.0, "EPSG:4326");
    auto lux = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                         " --cell 10 --dem " + q(dir / "lux.asc"));
    EXPECT_EQ(lux.exitCode, 1);
    EXPECT_NE(lux.err.find("sampled through the srs layer from the boreholes' EPSG:28992"),
              std::string::npos)
        << lux.err;
    EXPECT_NE(lux.err.find("covers none of the model's 4 cells"), std::string::npos) << lux.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.nc"));
    // The right SRS, but 10 km away: no overlap at all.
    writeDem(dir / "far.asc", 160000, 460000, 10, 7.0, "EPSG:28992");
    auto far = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                         " --cell 10 --dem " + q(dir / "far.asc"));
    EXPECT_EQ(far.exitCode, 1);
    EXPECT_NE(far.err.find("covers none of the model's"), std::string::npos) << far.err;
}

TEST(CliBoreholeQuirks, demInAConvertibleSrsIsSampledThroughTheSrsLayer) {
    TempDir dir("cli_dem_utm");
    // Holes in UTM 31N near Utrecht; the DEM in lat/long around them.
    writeFile(dir / "logs.csv", "id,x,y,z,from,to,unit,srs\n"
                                "A,643700,5774000,2,0,4,sand,EPSG:32631\n"
                                "A,643700,5774000,2,4,9,clay,EPSG:32631\n"
                                "B,643800,5774100,,0,5,sand,EPSG:32631\n"
                                "B,643800,5774100,,5,8,clay,EPSG:32631\n");
    std::string asc = "ncols 4\nnrows 4\nxllcorner 5.0\nyllcorner 52.0\ncellsize 0.1\n";
    for (int row = 0; row < 4; ++row) asc += "3 3 3 3\n";
    writeFile(dir / "dem.asc", asc);
    writeFile(dir / "dem.prj", "EPSG:4326");
    auto r = strataCli("convert " + q(dir / "logs.csv") + " " + q(dir / "m.nc") +
                       " --cell 20 --dem " + q(dir / "dem.asc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("sampled through the srs layer"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("taken from --dem " + (dir / "dem.asc").string() + " (OGC:CRS84), 3 m"),
              std::string::npos)
        << r.err;
}

} // namespace
