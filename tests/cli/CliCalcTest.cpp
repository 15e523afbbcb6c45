// strata calc run as a user would: sample scripts, --expr, --set, --dry-run, errors, threads.

#include "CliTestUtil.hpp"
#include "SampleVoxels.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {
// strata calc run from the source tree (the sample scripts name samples/ relative to it).
CommandResult calc(const std::string& args) {
    return runCommand("cd " + q(sourceDir()) + " && " + shellQuote(STRATA_EXE) + " calc " + args);
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

bool hasMaterial(const StackGrid& g, const std::string& name) {
    for (const auto& m : g.materials().entries())
        if (m.name == name)
            return true;
    return false;
}
} // namespace

TEST(CliCalcTest, localSampleScriptWritesItsModels) {
    TempDir dir("calc-local");
    auto r = calc("samples/calc/local.sma -q --set out=" + q(dir.path()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "stacks: 80 x 60 cells, 35517 intervals, 9 materials\n");
    EXPECT_EQ(r.err, ""); // -q: no summary
    auto sand = io::readStackNetcdf(dir / "sand.nc");
    EXPECT_TRUE(hasMaterial(sand, "sand"));
    EXPECT_TRUE(hasMaterial(sand, "other"));
    EXPECT_FALSE(hasMaterial(sand, "klei"));
    auto wet = io::readStackNetcdf(dir / "wet.nc");
    EXPECT_TRUE(hasMaterial(wet, "water"));
    auto noFine = io::readStackNetcdf(dir / "no_fine_sand.nc");
    EXPECT_FALSE(hasMaterial(noFine, "zand fijn"));
    auto bodies = io::readStackNetcdf(dir / "coarse_sand_bodies.nc");
    ASSERT_EQ(bodies.properties().size(), 1u);
    EXPECT_EQ(bodies.properties()[0].name, "body");
}

// The voxel oracle of the local script: every voxel of the sample classified on its own, as a
// voxel GIS would, against the script's stacks sampled at that voxel's centre.
TEST(CliCalcTest, localSampleScriptMatchesTheVoxelOracle) {
    TempDir dir("calc-local-oracle");
    ASSERT_EQ(calc("samples/calc/local.sma -q --set out=" + q(dir.path())).exitCode, 0);
    io::VoxelNetcdfReadOptions options;
    options.legendCsv = sourceDir() / "samples/geotop_lithoklasse.csv";
    const auto v = io::readVoxelNetcdf(sourceDir() / "samples/geotop_sample.nc", options);
    const auto sand = io::readStackNetcdf(dir / "sand.nc");
    const auto noFine = io::readStackNetcdf(dir / "no_fine_sand.nc");
    const std::set<std::string> sands{"zand fijn", "zand midden", "zand grof"};
    const auto& g = v.geometry;
    std::uint64_t checked = 0, fine = 0;
    for (std::uint32_t k = 0; k < g.nz; ++k)
        for (std::uint32_t j = 0; j < g.grid.ny; ++j)
            for (std::uint32_t i = 0; i < g.grid.nx; ++i) {
                const auto label = v.label(i, j, k);
                std::string name = "unknown";
                if (!(v.nodata && label == *v.nodata))
                    name = v.legend.count(label) ? v.legend.at(label).name : std::to_string(label);
                const Point3 p{g.grid.centreX(i), g.grid.centreY(j),
                               g.zBase + (double(k) + 0.5) * g.dz};
                const std::string wantSand =
                    name == "unknown" ? "unknown" : sands.count(name) ? "sand" : "other";
                const std::string wantNoFine = name == "zand fijn" ? "unknown" : name;
                ASSERT_EQ(sand.materials().at(sand.sample(p)).name, wantSand)
                    << "voxel (" << i << ", " << j << ", " << k << ")";
                ASSERT_EQ(noFine.materials().at(noFine.sample(p)).name, wantNoFine)
                    << "voxel (" << i << ", " << j << ", " << k << ")";
                ++checked;
                fine += name == "zand fijn";
            }
    EXPECT_EQ(checked, g.voxelCount());
    EXPECT_GT(fine, 0u); // the removed material is there to remove
}

namespace {
// The number after the `field`-th comma of the table row starting with `zone,`.
double zoneValue(const std::string& table, const std::string& zone, int field) {
    auto at = table.find("\n" + zone + ",");
    EXPECT_NE(at, std::string::npos) << zone;
    if (at == std::string::npos) return std::nan("");
    std::size_t p = at + 1;
    for (int f = 0; f < field; ++f) p = table.find(',', p) + 1;
    return std::stod(table.substr(p));
}
} // namespace

// The zonal script's table against counting the sample's voxels per unit.
TEST(CliCalcTest, zonalSampleScriptMatchesTheVoxelOracle) {
    TempDir dir("calc-zonal-oracle");
    ASSERT_EQ(calc("samples/calc/zonal.sma -q --set out=" + q(dir.path())).exitCode, 0);
    const auto sv = sampleVoxels();
    const auto& g = sv.v.geometry;
    const std::set<std::string> sands{"zand fijn", "zand midden", "zand grof", "grind"};
    std::uint64_t sand = 0, fineInSand = 0, other = 0;
    for (std::uint32_t k = 0; k < g.nz; ++k)
        for (std::uint32_t j = 0; j < g.grid.ny; ++j)
            for (std::uint32_t i = 0; i < g.grid.nx; ++i) {
                const auto n = sv.name(i, j, k);
                if (n == "unknown") continue;
                if (sands.count(n)) {
                    ++sand;
                    fineInSand += n == "zand fijn";
                } else {
                    ++other;
                }
            }
    const double voxel = g.grid.dx * g.grid.dy * g.dz;
    const auto table = readFile(dir / "fine_sand_per_unit.csv");
    EXPECT_NEAR(zoneValue(table, "sand", 2), 100.0 * double(fineInSand) / double(sand), 1e-9);
    EXPECT_NEAR(zoneValue(table, "sand", 3), double(fineInSand) * voxel, 1e-3);
    EXPECT_NEAR(zoneValue(table, "sand", 4), double(sand) * voxel, 1e-3);
    EXPECT_NEAR(zoneValue(table, "fine-grained", 4), double(other) * voxel, 1e-3);
}

// The geometric transformations of the lod script against moving every voxel centre.
TEST(CliCalcTest, lodSampleScriptTransformsMatchTheVoxelOracle) {
    TempDir dir("calc-lod-oracle");
    ASSERT_EQ(calc("samples/calc/lod.sma -q --set out=" + q(dir.path())).exitCode, 0);
    const auto sv = sampleVoxels();
    const auto& g = sv.v.geometry;
    const auto shifted = io::readStackNetcdf(dir / "shifted.nc");
    const auto rotated = io::readStackNetcdf(dir / "rotated.nc");
    const auto mirrored = io::readStackNetcdf(dir / "mirrored.nc");
    const double cx = g.grid.x0 + 0.5 * g.grid.nx * g.grid.dx;
    const double cy = g.grid.y0 + 0.5 * g.grid.ny * g.grid.dy;
    const auto nameAt = [](const StackGrid& m, const Point3& p) {
        return m.materials().at(m.sample(p)).name;
    };
    for (std::uint32_t k = 0; k < g.nz; ++k)
        for (std::uint32_t j = 0; j < g.grid.ny; ++j)
            for (std::uint32_t i = 0; i < g.grid.nx; ++i) {
                const auto n = sv.name(i, j, k);
                const auto p = sv.centre(i, j, k);
                ASSERT_EQ(nameAt(shifted, {p.x + 1000, p.y - 500, p.z + 2.5}), n)
                    << "shifted voxel (" << i << ", " << j << ", " << k << ")";
                // 90 degrees counter-clockwise about the grid's centre.
                ASSERT_EQ(nameAt(rotated, {cx - (p.y - cy), cy + (p.x - cx), p.z}), n)
                    << "rotated voxel (" << i << ", " << j << ", " << k << ")";
                ASSERT_EQ(nameAt(mirrored, {p.x, 2 * cy - p.y, p.z}), n)
                    << "mirrored voxel (" << i << ", " << j << ", " << k << ")";
            }
}

TEST(CliCalcTest, subsetSampleScriptWritesImagesRastersAndTables) {
    TempDir dir("calc-subset");
    auto r = calc("samples/calc/subset.sma --set out=" + q(dir.path()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("strata calc: samples/calc/subset.sma: 9 statements in"),
              std::string::npos);
    for (auto f :
         {"section.png", "slice_minus5.png", "block.nc", "klei_top.tif", "sand_thickness.tif"})
        EXPECT_TRUE(std::filesystem::file_size(dir / f) > 0) << f;
    EXPECT_TRUE(startsWith(readFile(dir / "section.csv"),
                           "distance,x,y,z,material_code,material_name\r\n"));
    EXPECT_TRUE(startsWith(readFile(dir / "klei_base.csv"), "x,y,value\r\n98"));
}

TEST(CliCalcTest, zonalSampleScriptWritesTheZoneTable) {
    TempDir dir("calc-zonal");
    auto r = calc("samples/calc/zonal.sma -q --set out=" + q(dir.path()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto table = readFile(dir / "fine_sand_per_unit.csv");
    EXPECT_TRUE(startsWith(table, "zone,code,percent,volume_m3,zone_volume_m3\r\n"));
    EXPECT_NE(table.find("\r\nsand,,"), std::string::npos);
    EXPECT_NE(table.find("\r\nfine-grained,,0,0,"), std::string::npos); // no fine sand there
    auto zones = io::readStackNetcdf(dir / "fine_sand_per_unit.nc");
    ASSERT_EQ(zones.properties().size(), 1u);
    EXPECT_EQ(zones.properties()[0].name, "percent");
    EXPECT_TRUE(startsWith(readFile(dir / "distance_to_klei.csv"), "x,y,z,value\r\n"));
}

TEST(CliCalcTest, lodAndFocalSampleScriptsRun) {
    TempDir dir("calc-lod");
    auto r = calc("samples/calc/lod.sma -q --set out=" + q(dir.path()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "stacks: 40 x 30 cells, 8844 intervals, 9 materials\n");
    auto lod = io::readStackNetcdf(dir / "lod2.nc");
    EXPECT_EQ(lod.grid().nx, 40u);
    EXPECT_EQ(lod.grid().dx, 200.0);
    EXPECT_TRUE(std::filesystem::exists(dir / "lod4.gml"));
    auto f = calc("samples/calc/focal.sma -q --set out=" + q(dir.path()));
    ASSERT_EQ(f.exitCode, 0) << f.err;
    EXPECT_TRUE(hasMaterial(io::readStackNetcdf(dir / "flooded.nc"), "water"));
    EXPECT_TRUE(startsWith(readFile(dir / "klei_normals.csv"), "x,y,z,nx,ny,nz\r\n"));
}

TEST(CliCalcTest, outputIsTheSameForAnyThreadCount) {
    TempDir one("calc-t1"), two("calc-t2");
    ASSERT_EQ(calc("samples/calc/local.sma -q --threads 1 --set out=" + q(one.path())).exitCode, 0);
    ASSERT_EQ(calc("samples/calc/local.sma -q --threads 2 --set out=" + q(two.path())).exitCode, 0);
    for (auto f : {"sand.nc", "wet.nc", "no_made_ground.nc", "coarse_sand_bodies.nc"})
        EXPECT_EQ(readFile(one / f), readFile(two / f)) << f;
}

TEST(CliCalcTest, exprRunsStatementsAndSetDefinesVariables) {
    auto r =
        calc("-q --expr 'x = n * 2; print(\"x =\", x, name + \"!\")' --set n=21 --set name=ok");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "x = 42 ok!\n");
}

TEST(CliCalcTest, errorsAreLocatedAndNothingRunsBeforeACheckError) {
    TempDir dir("calc-err");
    writeFile(dir / "bad.sma", "m = load(\"samples/geotop_sample.nc\")\n"
                               "save(m, out + \"/first.nc\")\n"
                               "g = generalize(m, factr = 2)\n");
    auto r = calc(q(dir / "bad.sma") + " --set out=" + q(dir.path()));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, "strata calc: error: " + (dir / "bad.sma").string() +
                         ":3:19: generalize() has no argument 'factr' (did you mean 'factor'?); "
                         "expected generalize(model: stacks, factor: number = 2, factor_y: "
                         "number = factor, rule: string = \"majority\") -> stacks\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "first.nc"));

    auto p = calc("--expr 'x = (1, 2'");
    EXPECT_EQ(p.exitCode, 1);
    EXPECT_EQ(p.err, "strata calc: error: <expr>:1:10: found the end of the statement; expected "
                     "',' or ')' closing the point (x, y) or (x, y, z)\n");

    auto m = calc("--expr 'm = load(\"samples/geotop_sample.nc\"); r = remove(m, \"zand\")'");
    EXPECT_EQ(m.exitCode, 1);
    EXPECT_EQ(m.err, "strata calc: error: <expr>:1:53: remove: no material is called \"zand\"; "
                     "the model has \"0\", \"1\", \"2\", \"3\", \"5\", \"6\", \"7\"\n");
}

TEST(CliCalcTest, dryRunChecksWithoutComputing) {
    TempDir dir("calc-dry");
    auto r = calc("samples/calc/local.sma --dry-run --set out=" + q(dir.path()));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "samples/calc/local.sma: checked 11 statements; variables: bodies "
                     "(stacks), m (stacks), sand (stacks), w (stacks), wet (stacks)\n");
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
    auto bad = calc("--dry-run --expr 'x = slice(1, 2)'");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(bad.err, "strata calc: error: <expr>:1:11: the argument 'model' of slice() must "
                       "be stacks, not number (the model)\n");
}

TEST(CliCalcTest, usageErrorsExitWithTwo) {
    EXPECT_EQ(calc("").exitCode, 2);
    EXPECT_EQ(calc("--set 9x=1 --expr 'print(1)'").exitCode, 2);
    EXPECT_EQ(calc("samples/calc/local.sma --expr 'print(1)'").exitCode, 2);
    EXPECT_EQ(calc("no_such_script.sma").exitCode, 2);
}

TEST(CliCalcTest, helpListsTheGrammarAndEveryFunction) {
    auto r = calc("--help");
    EXPECT_EQ(r.exitCode, 0);
    for (auto f : {"load(", "save(", "reclass(", "overlay(", "zonal_percent(", "generalize(",
                   "remove(", "section(", "surface(", "if(condition, then, else)"})
        EXPECT_NE(r.out.find(f), std::string::npos) << f;
}
