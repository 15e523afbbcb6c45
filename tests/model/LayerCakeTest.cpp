#include "strata/model/LayerCake.hpp"
#include "strata/model/CrossValidation.hpp"
#include "strata/model/HolePicks.hpp"
#include "strata/util/Error.hpp"

#include "model/ModelTestUtil.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace strata;
using namespace strata::model;
using strata::model::test::hole;
using strata::model::test::kAll;
using strata::model::test::optionsFor;

namespace {

// Height of the top of the highest interval of material `id` in a stack, metres above z_base.
std::optional<float> topOf(const StackView& s, MaterialId id) {
    for (std::size_t k = s.size(); k-- > 0;)
        if (s.material[k] == id)
            return s.top[k];
    return std::nullopt;
}
} // namespace

TEST(HolePicksTest, thicknessesFollowTheColumnWithGapsSplitAndRepeatsSummed) {
    auto h = hole("H", 0, 0, 10,
                  {{0.5, 2, "A"}, {3, 4, "B"}, {4, 5, "A"}, {5, 6, ""}, {6, 8, "C"}, {8, 9, ""}});
    auto p = pickHole(h, {"A", "B", "C", "D"});
    EXPECT_EQ(p.deepestUnit, 2);
    ASSERT_EQ(p.thicknessM.size(), 3u);
    // A: 0-2 (top gap included) + 2-2.5 (half the gap) + 4-5.5 (repeat + half the gap) = 4
    EXPECT_DOUBLE_EQ(p.thicknessM[0], 4.0);
    EXPECT_DOUBLE_EQ(p.thicknessM[1], 1.5); // 2.5-4
    EXPECT_DOUBLE_EQ(p.thicknessM[2], 2.5); // 5.5-8: a lower bound, the hole ends in C
    EXPECT_DOUBLE_EQ(p.bottomDepthM, 8.0);  // the trailing gap is not counted
    EXPECT_TRUE(p.isKnown(1));
    EXPECT_FALSE(p.isKnown(2));
    EXPECT_DOUBLE_EQ(p.baseDepthM(1), 5.5);
    EXPECT_EQ(pickHole(hole("E", 0, 0, 0, {{0, 1, "Z"}}), {"A"}).deepestUnit, -1);
}

TEST(LayerCakeTest, everyInterpolatorHonoursTheLogsAndNeverCrossesHorizons) {
    auto set = test::syntheticSet(150, 5);
    for (auto kind : kAll) {
        auto r = buildLayerCake(set, optionsFor(kind, 25.0));
        SCOPED_TRACE(std::string(interpolatorName(kind)));
        EXPECT_EQ(r.column.units, (std::vector<std::string>{"A", "B", "C"}));
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        EXPECT_EQ(
            r.boreholesUsed.size() +
                std::size_t(std::count_if(r.warnings.begin(), r.warnings.end(),
                                          [](auto& w) { return w.kind == WarningKind::SameCell; })),
            set.holes.size());
    }
}

// Holes in pairs 5 m apart with the same collar elevation but unrelated from pair to pair
// (nearest wins the top's LOOCV: it predicts the twin exactly) over smooth unit thicknesses
// (kriging wins the deeper unit; linear wins unit A, whose thickness pinches out along a kink):
// auto picks per variable, records the choice, and keeps every invariant.
TEST(LayerCakeTest, autoChoosesPerVariableAndHonoursTheLogs) {
    test::SyntheticTruth t{500000.0, 5700000.0};
    auto set = test::syntheticSet(100, 6, t.x0, t.y0, 500.0);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 20.0);
    for (std::size_t k = 0, n = set.holes.size(); k < n; ++k) {
        auto& h = set.holes[k];
        h.collarZ = 10.0 + u(rng);
        double x = h.x + 5.0, a = t.thicknessA(x, h.y), b = t.thicknessB(x, h.y);
        std::vector<test::Iv> ivs{{a, a + b, "B"}, {a + b, a + b + 4.0, "C"}};
        if (a > 0)
            ivs.insert(ivs.begin(), {0.0, a, "A"});
        set.holes.push_back(test::hole(h.id + "b", x, h.y, h.collarZ, ivs));
    }
    InterpolatorKind kinds[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                InterpolatorKind::Kriging, InterpolatorKind::Auto};
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        auto o = optionsFor(InterpolatorKind::Auto, 2.5);
        o.method = method;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        ASSERT_EQ(r.fits.size(), 3u);
        EXPECT_EQ(r.fits[0].chosen, InterpolatorKind::Nearest);
        EXPECT_EQ(r.fits[1].chosen, InterpolatorKind::Linear);
        EXPECT_EQ(r.fits[2].chosen, InterpolatorKind::Kriging);
        EXPECT_FALSE(r.fits[1].variogram); // the fit of the chosen kind
        EXPECT_TRUE(r.fits[2].variogram);
        auto rs = crossValidate(set, o, kinds);
        ASSERT_EQ(rs.size(), 12u);
        for (std::size_t h = 0; h < 3; ++h) { // records by kind, then horizon
            const auto& a = rs[9 + h];
            EXPECT_EQ(a.interpolator, "auto");
            EXPECT_EQ(a.chosen, interpolatorName(r.fits[h].chosen)) << a.horizon;
            // Each unit's base also by thickness or depth, the same choice in both.
            EXPECT_EQ(a.method, h == 0 ? "" : horizonMethodName(r.fits[h].method)) << a.horizon;
            if (h > 0) {
                EXPECT_EQ(r.fits[h].variable, std::string(horizonMethodName(r.fits[h].method)) +
                                                  ":" + r.column.units[h - 1]);
            }
            // Here each variable's best kind is also best along every path above it.
            for (std::size_t k = 0; k < 3; ++k)
                EXPECT_LE(a.rmseM, rs[3 * k + h].rmseM)
                    << a.horizon << " " << rs[3 * k].interpolator;
        }
    }
    // A fixed kind is recorded as such, and so is the fixed method.
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth}) {
        auto o = optionsFor(InterpolatorKind::Idw, 25.0);
        o.method = method;
        auto r = buildLayerCake(set, o);
        for (const auto& f : r.fits) {
            EXPECT_EQ(f.chosen, InterpolatorKind::Idw);
            EXPECT_EQ(f.method, method);
        }
        InterpolatorKind idw[] = {InterpolatorKind::Idw};
        for (const auto& a : crossValidate(set, o, idw))
            EXPECT_EQ(a.method, a.horizon == "top" ? "" : horizonMethodName(method));
    }
}

TEST(LayerCakeTest, depthMethodAlsoHonoursTheLogsAndNeverCrossesHorizons) {
    auto set = test::withShallowHoles(test::syntheticSet(150, 15));
    // Auto mixes thicknesses, depths and elevations per unit; for its first unit thickness and
    // depth tie (the thickness of the first unit is the depth of its base), which stays with
    // the method asked for.
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth, HorizonMethod::Elevation})
        for (auto kind :
             {InterpolatorKind::Nearest, InterpolatorKind::Idw, InterpolatorKind::Kriging,
              InterpolatorKind::UniversalKriging, InterpolatorKind::Auto}) {
            auto o = optionsFor(kind, 25.0);
            o.method = method;
            auto r = buildLayerCake(set, o);
            SCOPED_TRACE(std::string(horizonMethodName(method)) + " " +
                         std::string(interpolatorName(kind)));
            test::expectHorizonsNeverCross(r);
            test::expectExactAtBoreholes(r, set);
            auto chosen = r.fits[1].method;
            bool tie = method != HorizonMethod::Elevation && chosen != HorizonMethod::Elevation;
            if (kind != InterpolatorKind::Auto || tie) {
                EXPECT_EQ(chosen, method);
            }
            EXPECT_EQ(r.fits[1].variable, std::string(horizonMethodName(chosen)) + ":A");
        }
}

// Made ground levelled onto a flat terrace: the ground (a DEM) is rough at the scale of the
// hole spacing, the base of the made ground lies at 2.0 m above datum everywhere. Thickness
// and depth below the DEM are as rough as the ground; the base's elevation is flat, so
// interpolating it directly predicts it exactly and auto takes that, whatever method it starts
// from. (With collars as the top, depth would be exact too: the same weights on z and z - 2.)
TEST(LayerCakeTest, autoTakesTheElevationOfAFlatBaseUnderRoughGround) {
    auto ground = [](double x, double y) { return 5.0 + std::sin(x / 7.0) * std::cos(y / 5.0); };
    field::BoreholeSet set;
    set.srs = "EPSG:32631";
    std::mt19937_64 rng(44);
    std::uniform_real_distribution<double> u(0.0, 400.0);
    for (int k = 0; k < 60; ++k) {
        double x = 500000.0 + u(rng), y = 5700000.0 + u(rng), z = ground(x, y);
        set.holes.push_back(
            hole("H" + std::to_string(k), x, y, z,
                 {{0.0, z - 2.0, "MG"}, {z - 2.0, z + 3.0 + 0.01 * (x - 500000.0), "CLAY"}}));
    }
    InterpolatorKind kinds[] = {InterpolatorKind::Kriging, InterpolatorKind::Auto};
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth, HorizonMethod::Elevation}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        auto o = optionsFor(InterpolatorKind::Auto, 20.0);
        o.method = method;
        o.topSurface = ground;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        ASSERT_EQ(r.fits.size(), 2u);
        EXPECT_EQ(r.fits[1].method, HorizonMethod::Elevation);
        EXPECT_EQ(r.fits[1].variable, "elevation:MG");
        auto rs = crossValidate(set, o, kinds);
        ASSERT_EQ(rs.size(), 4u); // top and base:MG, per kind
        EXPECT_EQ(rs[3].horizon, "base:MG");
        EXPECT_EQ(rs[3].method, "elevation");
        EXPECT_LT(rs[3].rmseM, 1e-9);
        // Kriging alone on thickness or depth is as rough as the ground.
        EXPECT_EQ(rs[1].rmseM > 0.3, method != HorizonMethod::Elevation) << rs[1].rmseM;
        // Away from the holes the base stays at 2.0 m.
        for (std::uint64_t c = 0; c < r.grid.cellCount(); c += 7) {
            auto st = r.grid.stack(c);
            if (st.size() == 2 && r.grid.cellFlags()[c] == 0) {
                EXPECT_NEAR(r.grid.zBase() + st.top[0], 2.0, 1e-5) << c;
            }
        }
    }
}

TEST(LayerCakeTest, materialsGridAndBaseComeFromTheBoreholes) {
    auto set = test::syntheticSet(40, 6);
    auto r = buildLayerCake(set, optionsFor(InterpolatorKind::Idw, 50.0));
    const auto& m = r.grid.materials();
    ASSERT_GE(m.size(), 4u);
    EXPECT_EQ(m.at(1).code, "A");
    EXPECT_EQ(m.at(1).name, "sand A");
    EXPECT_EQ(m.at(3).name, "chalk C");
    const auto& g = r.grid.grid();
    EXPECT_EQ(g.srs, "EPSG:32631");
    EXPECT_EQ(std::fmod(g.x0, 50.0), 0.0); // origin snapped to whole cells
    double deepest = INFINITY;
    for (const auto& h : set.holes) {
        deepest = std::min(deepest, h.collarZ - h.intervals.back().baseDepthM);
        EXPECT_TRUE(g.cellAt(h.x, h.y).has_value());
        // the margin: one cell of room on every side
        EXPECT_GE(h.x - g.x0, 50.0);
        EXPECT_GE(g.x0 + g.nx * g.dx - h.x, 50.0);
    }
    EXPECT_DOUBLE_EQ(r.grid.zBase(), deepest);
    ASSERT_EQ(r.fits.size(), 3u); // top, thickness A, thickness B; C fills to the base
    EXPECT_EQ(r.fits[0].variable, "top");
    EXPECT_EQ(r.fits[2].variable, "thickness:B");
}

TEST(LayerCakeTest, unitsPinchOutWhereTheBoreholesShowThemAbsent) {
    auto set = test::syntheticSet(300, 7);
    auto r = buildLayerCake(set, optionsFor(InterpolatorKind::Kriging, 40.0));
    std::size_t withA = 0, withoutA = 0;
    for (std::uint64_t c = 0; c < r.grid.cellCount(); ++c)
        (topOf(r.grid.stack(c), 1) ? withA : withoutA)++;
    EXPECT_GT(withA, r.grid.cellCount() / 10);
    EXPECT_GT(withoutA, r.grid.cellCount() / 10);
}

TEST(LayerCakeTest, modelFollowsTheTruthBetweenBoreholes) {
    auto set = test::syntheticSet(400, 8);
    test::SyntheticTruth t{500000.0, 5700000.0};
    auto r = buildLayerCake(set, optionsFor(InterpolatorKind::Kriging, 50.0));
    const auto& g = r.grid.grid();
    double sum2 = 0.0;
    std::size_t n = 0;
    for (std::uint32_t j = 2; j + 2 < g.ny; ++j)
        for (std::uint32_t i = 2; i + 2 < g.nx; ++i) {
            auto s = r.grid.stack(CellIndex{i, j});
            double x = g.centreX(i), y = g.centreY(j);
            double want = t.ground(x, y) - t.thicknessA(x, y) - t.thicknessB(x, y);
            auto got = topOf(s, 3); // top of C = base of B
            ASSERT_TRUE(got);
            double e = (r.grid.zBase() + *got) - want;
            sum2 += e * e, ++n;
        }
    EXPECT_LT(std::sqrt(sum2 / double(n)), 0.25); // metres; the horizon spans ~16 m
}

TEST(LayerCakeTest, gapsBecomeUnknownAndTheModelContinuesBelowShallowHoles) {
    field::BoreholeSet set;
    set.holes = {hole("DEEP1", 0, 0, 10, {{0, 2, "A"}, {2, 10, "B"}, {10, 20, "C"}}),
                 hole("DEEP2", 100, 0, 10, {{0, 2, "A"}, {2, 10, "B"}, {10, 20, "C"}}),
                 hole("GAP", 50, 0, 10, {{0, 2, "A"}, {4, 6, "B"}}),
                 hole("PIT", 0, 100, 10, {{0, 1, "A"}})};
    auto o = optionsFor(InterpolatorKind::Idw, 10.0);
    auto r = buildLayerCake(set, o);
    test::expectHorizonsNeverCross(r);
    test::expectExactAtBoreholes(r, set);
    EXPECT_EQ(r.grid.sample({55, 5, 10 - 3.0}), kUnknownMaterial); // the gap 2-4 m
    EXPECT_EQ(r.grid.sample({55, 5, 10 - 8.0}), 2);                // below GAP: modelled B
    EXPECT_EQ(r.grid.sample({55, 5, 10 - 15.0}), 3);               // and C down to the base
    EXPECT_EQ(r.grid.sample({5, 105, 10 - 0.5}), 1);               // the pit's own log
    EXPECT_EQ(r.grid.sample({5, 105, 10 - 1.5}), 1); // A goes on: the pit ended inside it
    EXPECT_EQ(r.grid.sample({5, 105, 10 - 12.0}), 3);
    EXPECT_DOUBLE_EQ(r.grid.zBase(), -10.0);
}

TEST(LayerCakeTest, explicitGridAndBase) {
    auto set = test::syntheticSet(60, 9);
    auto o = optionsFor(InterpolatorKind::Idw, 1.0);
    o.grid = Grid2D{500000.0, 5700000.0, 100.0, 100.0, 10, 5, "EPSG:32631"};
    o.zBaseM = 0.0;
    auto r = buildLayerCake(set, o);
    EXPECT_EQ(r.grid.grid(), *o.grid);
    EXPECT_EQ(r.grid.zBase(), 0.0);
    test::expectHorizonsNeverCross(r);
    auto outside = std::count_if(r.warnings.begin(), r.warnings.end(),
                                 [](auto& w) { return w.kind == WarningKind::OutsideGrid; });
    EXPECT_EQ(outside, 1); // all holes beyond the grid, in one warning
}

TEST(LayerCakeTest, topSurfaceFromAGridReplacesTheCollarsAwayFromBoreholes) {
    auto set = test::syntheticSet(50, 10);
    auto o = optionsFor(InterpolatorKind::Idw, 100.0);
    o.zBaseM = -40.0;
    SurfaceGrid dem;
    dem.grid = Grid2D{499000.0, 5699000.0, 500.0, 500.0, 10, 10, ""};
    dem.heightsM.assign(100, 30.0);
    dem.heightsM[0] = NAN; // no data in one corner cell: bilinear falls back to its neighbours
    o.topSurface = surfaceFromGrid(dem);
    auto r = buildLayerCake(set, o);
    test::expectHorizonsNeverCross(r);
    test::expectExactAtBoreholes(r, set);
    for (std::uint64_t c = 0; c < r.grid.cellCount(); ++c) {
        if (r.grid.cellFlags()[c])
            continue;
        auto s = r.grid.stack(c);
        ASSERT_GT(s.size(), 0u);
        EXPECT_FLOAT_EQ(s.top.back(), 70.0f);
    }
}

TEST(LayerCakeTest, surfaceFromGridInterpolatesBetweenCentres) {
    SurfaceGrid g;
    g.grid = Grid2D{0, 0, 10, 10, 2, 1, ""};
    g.heightsM = {0.0, 10.0};
    auto f = surfaceFromGrid(g);
    EXPECT_DOUBLE_EQ(f(5, 5), 0.0);
    EXPECT_DOUBLE_EQ(f(10, 5), 5.0);
    EXPECT_DOUBLE_EQ(f(15, 5), 10.0);
    EXPECT_DOUBLE_EQ(f(19, 5), 10.0); // clamped in the edge half-cell
    EXPECT_TRUE(std::isnan(f(25, 5)));
    g.heightsM = {1.0};
    EXPECT_THROW(surfaceFromGrid(g), ValueError);
}

TEST(LayerCakeTest, badLogsAreValueErrorsNamingTheBoreholeAndDepths) {
    field::BoreholeSet set;
    set.holes = {hole("OK", 0, 0, 10, {{0, 2, "A"}}),
                 hole("BH7", 5, 0, 10, {{0, 2.5, "A"}, {2.0, 4.0, "B"}})};
    try {
        buildLayerCake(set, {});
        FAIL() << "expected a ValueError";
    } catch (const ValueError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("BH7"), std::string::npos) << m;
        EXPECT_NE(m.find("0-2.5 m"), std::string::npos) << m;
        EXPECT_NE(m.find("2-4 m"), std::string::npos) << m;
    }
    set.holes[1] = hole("NEG", 5, 0, 10, {{-1, 2, "A"}});
    EXPECT_THROW(buildLayerCake(set, {}), ValueError);
    set.holes[1] = hole("NAN", NAN, 0, 10, {{0, 2, "A"}});
    EXPECT_THROW(buildLayerCake(set, {}), ValueError);
    EXPECT_THROW(buildLayerCake(field::BoreholeSet{}, {}), ValueError);
    field::BoreholeSet empty;
    empty.holes = {hole("E", 0, 0, 1, {{0, 1, ""}})};
    EXPECT_THROW(buildLayerCake(empty, {}), ValueError);
    auto o = LayerCakeOptions{};
    o.cellSizeM = 0.0;
    EXPECT_THROW(buildLayerCake(test::syntheticSet(5, 1), o), ValueError);
}
