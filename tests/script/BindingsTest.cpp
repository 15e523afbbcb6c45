// Script calls give what the library calls give, and overlay with a rule agrees with the same
// rule applied voxel by voxel.

#include "ScriptTestUtil.hpp"

#include "algebra/AlgebraOracle.hpp"
#include "strata/algebra/Generalize.hpp"
#include "strata/algebra/MaterialRef.hpp"
#include "strata/algebra/ObjectOps.hpp"
#include "strata/algebra/Overlay.hpp"
#include "strata/algebra/Reclass.hpp"
#include "strata/algebra/Subset.hpp"
#include "strata/algebra/Zonal.hpp"
#include "strata/core/StackBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace strata;
using namespace strata::test;
using script::Value;

namespace {
StackGrid layered(std::uint64_t seed, std::vector<std::int64_t> palette, double zBase = -50.0,
                  std::uint32_t nx = 12, std::uint32_t ny = 9) {
    LayeredSpec spec;
    spec.nx = nx, spec.ny = ny, spec.nz = 40;
    spec.seed = seed;
    spec.palette = std::move(palette);
    spec.zBase = zBase;
    return buildStacks(makeLayeredVolume(spec));
}

// overlay(m, n, if(b == "2" or b == "3", b, a)) done on voxels: the names at every voxel centre.
StackGrid voxelOverlay(const StackGrid& m, const StackGrid& n) {
    const double zBase = std::min(m.zBase(), n.zBase());
    const std::uint32_t nz = 60;
    auto a = sampleNames(m, zBase, 0.5, nz);
    auto b = sampleNames(n, zBase, 0.5, nz);
    NameVolume out;
    out.grid = m.grid();
    out.zBase = zBase;
    out.dz = 0.5;
    out.nz = nz;
    out.labels.resize(a.labels.size());
    for (std::size_t v = 0; v < a.labels.size(); ++v) {
        const std::string& nb = b.names[b.labels[v]];
        out.labels[v] = out.intern(nb == "2" || nb == "3" ? nb : a.names[a.labels[v]]);
    }
    return stacksOf(out);
}
} // namespace

TEST(ScriptBindingsTest, overlayRuleAgreesWithTheVoxelOracle) {
    for (double zBase : {-50.0, -48.5}) { // the second operand on another, voxel-aligned base
        auto m = layered(1, {1, 2, 3, 4, 5});
        auto n = layered(7, {3, 6, 2, 7}, zBase);
        auto r = runText("w = overlay(m, n, if(b == \"2\" or b == \"3\", b, a))",
                         {{"m", Value::stacks(m)}, {"n", Value::stacks(n)}});
        const auto& w = r.vars.at("w").asStacks();
        EXPECT_TRUE(w.isCanonical());
        EXPECT_EQ(fieldDifference(w, voxelOverlay(m, n)), "") << "zBase " << zBase;
    }
}

TEST(ScriptBindingsTest, overlayCarriesPropertiesWhenAsked) {
    auto m = layered(1, {1, 2, 3, 4, 5});
    std::vector<float> density(m.intervalCount());
    for (std::size_t k = 0; k < density.size(); ++k) density[k] = 1500.0f + float(k);
    m.addProperty({"density", "kg/m3", density});
    auto n = layered(7, {3, 6, 2, 7});
    auto r = runText("w = overlay(m, n, if(b == \"2\" or b == \"3\", b, a), properties = true)\n"
                     "v = overlay(m, n, if(b == \"2\" or b == \"3\", b, a))",
                     {{"m", Value::stacks(m)}, {"n", Value::stacks(n)}});
    const auto& w = r.vars.at("w").asStacks();
    ASSERT_EQ(w.properties().size(), 1u);
    EXPECT_EQ(w.properties()[0].name, "density");
    EXPECT_EQ(w.properties()[0].unit, "kg/m3");
    EXPECT_TRUE(r.vars.at("v").asStacks().properties().empty());
    // The voxels' materials: the densities split pieces, merged again without them.
    StackBuildSpec spec = specLike(w);
    spec.properties.clear();
    const auto merged = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        const auto st = w.stack(c);
        for (std::size_t k = 0; k < st.size(); ++k) sink.push(st.material[k], st.top[k]);
    });
    EXPECT_EQ(fieldDifference(merged, voxelOverlay(m, n)), "");
    EXPECT_EQ(merged, r.vars.at("v").asStacks());
    EXPECT_GT(w.intervalCount(), merged.intervalCount()) << "the densities split pieces";
}

TEST(ScriptBindingsTest, edgeCaseGridsOverlay) {
    // 1 x 1 and 1 x N grids, and an all-unknown result.
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 7u}, std::pair{7u, 1u}}) {
        auto m = layered(3, {1, 2}, -50.0, nx, ny);
        auto n = layered(4, {2, 3}, -50.0, nx, ny);
        auto r = runText("w = overlay(m, n, if(b == \"2\" or b == \"3\", b, a))\n"
                         "u = overlay(m, n, \"unknown\")",
                         {{"m", Value::stacks(m)}, {"n", Value::stacks(n)}});
        EXPECT_EQ(fieldDifference(r.vars.at("w").asStacks(), voxelOverlay(m, n)), "");
        EXPECT_EQ(r.vars.at("u").asStacks().intervalCount(), 0u);
    }
}

TEST(ScriptBindingsTest, callsGiveWhatTheLibraryGives) {
    auto m = layered(2, {1, 2, 3, 4});
    auto r = runText("c = reclass(m, {\"1\": \"x\", \"2\": \"x\"}, default = \"y\")\n"
                     "g = generalize(m, factor = 3)\n"
                     "rm = remove(m, \"3\", collapse = true)\n"
                     "s = surface(m, [\"2\", \"4\"], \"thickness\")\n"
                     "x = section(m, from = (100050, 450050), to = (101150, 450850), dz = 0.25)\n"
                     "z = zonal_percent(m, c, \"1\")\n",
                     {{"m", Value::stacks(m)}});
    EXPECT_EQ(r.vars.at("c").asStacks(),
              algebra::reclass(m, {{"1", "x"}, {"2", "x"}}, std::string("y")));
    algebra::LodSpec lod;
    lod.factorX = lod.factorY = 3;
    EXPECT_EQ(r.vars.at("g").asStacks(), algebra::generalize(m, lod).grid);
    EXPECT_EQ(r.vars.at("rm").asStacks(), algebra::removeMaterial(m, "3", {true}));
    EXPECT_EQ(r.vars.at("s").asRaster(), algebra::surface(m, std::vector<std::string>{"2", "4"},
                                                          algebra::SurfaceKind::Thickness));
    std::vector<field::MapPoint> path{{100050, 450050}, {101150, 450850}};
    algebra::SectionOptions so;
    so.dzM = 0.25;
    EXPECT_EQ(r.vars.at("x").asImage(), algebra::section(m, path, so));
    const auto& c = r.vars.at("c").asStacks();
    auto zonal = algebra::zonalPercentage(m, algebra::resolveMaterial(m.materials(), "1"), c);
    EXPECT_EQ(r.vars.at("z").asZones().table, zonal.table);
    EXPECT_EQ(r.vars.at("z").asZones().stacks, zonal.field);
}

TEST(ScriptBindingsTest, resultsDoNotDependOnThreads) {
    auto m = layered(5, {1, 2, 3, 4, 5, 6});
    const std::string text = "w = overlay(m, generalize(m, factor = 1), if(a == \"4\", \"x\", b))\n"
                             "g = generalize(m, factor = 2)\n"
                             "d = distance(m, \"2\")\n";
    auto one = runText(text, {{"m", Value::stacks(m)}}, 1);
    auto two = runText(text, {{"m", Value::stacks(m)}}, 2);
    for (auto v : {"w", "g"})
        EXPECT_EQ(one.vars.at(v).asStacks(), two.vars.at(v).asStacks()) << v;
    EXPECT_EQ(one.vars.at("d").asPoints(), two.vars.at("d").asPoints());
}

TEST(ScriptBindingsTest, argumentErrorsPointAtTheArgument) {
    auto vars = modelVars();
    EXPECT_EQ(scriptError("r = remove(m, \"zand\")", vars).substr(0, 28),
              "t.sma:1:15: remove: no mater");
    EXPECT_EQ(scriptError("g = generalize(m, factor = 1.5)", vars),
              "t.sma:1:28: generalize: factor = 1.5 must be a whole number from 1 to 1048576");
    EXPECT_EQ(scriptError("g = generalize(m, rule = \"majorty\")", vars),
              "t.sma:1:26: generalize: rule = \"majorty\" is not one of \"majority\" (did you "
              "mean \"majority\"?)");
    EXPECT_EQ(scriptError("x = section(m, from = (1, 2, 3), to = (4, 5))", vars),
              "t.sma:1:23: section: from must be a map point (x, y) in the model's SRS units");
    EXPECT_EQ(scriptError("save(m, \"out.xyz\")", vars).substr(0, 20), "t.sma:1:9: save: out");
    EXPECT_EQ(scriptError("save(slice(m, 0), \"out.tif\")", vars),
              "t.sma:1:19: save: a value of type image is saved as .png, .csv or .nc; the path "
              "'out.tif' has none of these extensions");
}

TEST(ScriptBindingsTest, overlayRuleOnThousandsOfIntervalsAndHairThinOnes) {
    // One stack of 5000 alternating intervals, one with 1e-7 m intervals: the script's rule
    // gives what the library's overlay gives with the same rule written in C++.
    auto table = namedTable({"klei", "zand", "veen"});
    std::vector<HandInterval> thick, thin;
    for (int k = 0; k < 5000; ++k)
        thick.emplace_back(MaterialId(1 + k % 3), 0.01f * float(k + 1));
    float z = 10.0f;
    for (int k = 0; k < 50; ++k) {
        z = std::nextafter(z + 1e-7f, 100.0f);
        thin.emplace_back(MaterialId(1 + k % 2), z);
    }
    Grid2D grid;
    grid.nx = 2, grid.ny = 1;
    auto m = handGrid(grid, 0.0, table, {thick, thin});
    auto n = handGrid(grid, 0.0, table, {thin, thick});
    auto r = runText("w = overlay(m, n, if(a == \"veen\" or b == \"unknown\", a, "
                     "if(b == \"zand\", \"sand\", b)))",
                     {{"m", Value::stacks(m)}, {"n", Value::stacks(n)}});
    MaterialTable result = table;
    MaterialId sand = result.add({"sand", "", std::nullopt});
    auto expected = algebra::overlay(std::vector<const StackGrid*>{&m, &n}, result,
                                     [&](const algebra::OverlayPiece& p) {
                                         MaterialId a = p.material[0], b = p.material[1];
                                         if (a == 3 || b == 0)
                                             return a;
                                         return b == 2 ? sand : b;
                                     });
    EXPECT_EQ(r.vars.at("w").asStacks(), expected);
    EXPECT_GT(expected.intervalCount(), 2000u);
}
