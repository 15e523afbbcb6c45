#include "strata/model/CrossValidation.hpp"

#include "model/ModelTestUtil.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace strata;
using namespace strata::model;

namespace {
constexpr InterpolatorKind kAll[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                     InterpolatorKind::Kriging, InterpolatorKind::UniversalKriging};

const CrossValidationRecord& find(const std::vector<CrossValidationRecord>& rs,
                                  const std::string& interp, const std::string& horizon) {
    for (const auto& r : rs)
        if (r.interpolator == interp && r.horizon == horizon)
            return r;
    throw std::runtime_error("no record " + interp + " " + horizon);
}

// The collar positions (relative to the grid origin) and elevations of every hole but `h`.
std::pair<std::vector<Point2>, std::vector<double>> collarsWithout(const field::BoreholeSet& set,
                                                                   const Grid2D& g, std::size_t h) {
    std::vector<Point2> p;
    std::vector<double> v;
    for (std::size_t k = 0; k < set.holes.size(); ++k)
        if (k != h) {
            p.push_back({set.holes[k].x - g.x0, set.holes[k].y - g.y0});
            v.push_back(set.holes[k].collarZ);
        }
    return {p, v};
}
} // namespace

TEST(CrossValidationTest, oneRecordPerInterpolatorAndHorizon) {
    auto set = test::syntheticSet(200, 21);
    LayerCakeOptions o;
    o.cellSizeM = 5.0;
    auto rs = crossValidate(set, o, kAll);
    ASSERT_EQ(rs.size(), 3 * std::size(kAll));
    for (auto kind : kAll)
        for (std::string h : {"top", "base:A", "base:B"}) {
            const auto& r = find(rs, std::string(interpolatorName(kind)), h);
            EXPECT_EQ(r.count, 200u);
            EXPECT_GT(r.rmseM, 0.0); // the held-out value is never seen
            EXPECT_GE(r.maxM, r.rmseM);
            EXPECT_GE(r.seconds, 0.0);
        }
    // On a smooth truth kriging should win clearly.
    EXPECT_LT(find(rs, "kriging", "base:B").rmseM, find(rs, "idw", "base:B").rmseM);
    EXPECT_LT(find(rs, "idw", "base:B").rmseM, find(rs, "nearest", "base:B").rmseM);
}

// LOOCV in one process must equal refitting without each hole (IDW has no fitted parameter).
TEST(CrossValidationTest, equalsRebuildingWithoutEachHole) {
    auto set = test::syntheticSet(60, 22);
    LayerCakeOptions o;
    o.cellSizeM = 5.0;
    o.interpolator.kind = InterpolatorKind::Idw;
    InterpolatorKind idw[] = {InterpolatorKind::Idw};
    auto rs = crossValidate(set, o, idw);
    auto g = gridForBoreholes(set, 5.0, 5.0);
    double sum2 = 0.0;
    for (std::size_t h = 0; h < set.holes.size(); ++h) {
        auto [p, v] = collarsWithout(set, g, h);
        ScatterInterpolator s(p, v, o.interpolator);
        double e = s.predict(set.holes[h].x - g.x0, set.holes[h].y - g.y0) - set.holes[h].collarZ;
        sum2 += e * e;
    }
    EXPECT_NEAR(find(rs, "idw", "top").rmseM, std::sqrt(sum2 / 60.0), 1e-9);
}

// Shallow holes inform the thickness of A but not the depth of B: the thickness method uses
// them for base:B, the depth method only the holes that reach it. Both count the same holes.
TEST(CrossValidationTest, bothMethodsEvaluateTheHolesThatReachEachHorizon) {
    auto set = test::withShallowHoles(test::syntheticSet(150, 24));
    LayerCakeOptions o;
    o.cellSizeM = 5.0;
    InterpolatorKind kriging[] = {InterpolatorKind::Kriging};
    auto thick = crossValidate(set, o, kriging);
    o.method = HorizonMethod::Depth;
    auto depth = crossValidate(set, o, kriging);
    EXPECT_EQ(find(thick, "kriging", "base:B").count, 100u);
    EXPECT_EQ(find(depth, "kriging", "base:B").count, 100u);
    EXPECT_EQ(find(depth, "kriging", "base:A").count, 150u);
    // The top and the first horizon do not depend on the method.
    EXPECT_DOUBLE_EQ(find(thick, "kriging", "top").rmseM, find(depth, "kriging", "top").rmseM);
    EXPECT_NEAR(find(thick, "kriging", "base:A").rmseM, find(depth, "kriging", "base:A").rmseM,
                1e-9);
}

TEST(CrossValidationTest, aTopSurfaceIsComparedWithTheCollars) {
    auto set = test::syntheticSet(30, 23);
    LayerCakeOptions o;
    o.topSurface = [](double, double) { return 25.0; };
    InterpolatorKind idw[] = {InterpolatorKind::Idw};
    auto rs = crossValidate(set, o, idw);
    double sum2 = 0.0, worst = 0.0;
    for (const auto& h : set.holes) {
        sum2 += (25.0 - h.collarZ) * (25.0 - h.collarZ);
        worst = std::max(worst, std::abs(25.0 - h.collarZ));
    }
    EXPECT_NEAR(find(rs, "idw", "top").rmseM, std::sqrt(sum2 / 30.0), 1e-9);
    EXPECT_NEAR(find(rs, "idw", "top").maxM, worst, 1e-9);
}

TEST(CrossValidationTest, horizonsKnownAtFewerThanTwoHolesHaveNoRecord) {
    field::BoreholeSet set;
    set.holes = {test::hole("A", 0, 0, 5, {{0, 1, "X"}, {1, 2, "Y"}}),
                 test::hole("B", 20, 0, 6, {{0, 2, "X"}})};
    InterpolatorKind k[] = {InterpolatorKind::Kriging};
    auto rs = crossValidate(set, {}, k);
    ASSERT_EQ(rs.size(), 1u); // base:X is known only at A
    EXPECT_EQ(rs[0].horizon, "top");
    EXPECT_DOUBLE_EQ(rs[0].rmseM, 1.0);
}

TEST(CrossValidationTest, tableAndJsonFormats) {
    std::vector<CrossValidationRecord> rs{
        {"idw", "top", 31, 0.125, 0.5, 0.0015, "", ""},
        {"kriging", "base:\"X\"", 9, 2.0, 3.25, 1.0, "kriging", "thickness"},
        {"auto", "top", 31, 0.1, 0.5, 0.01, "nearest", ""},
        {"auto", "base:Y", 9, 1.5, 2.0, 0.02, "kriging", "depth"}};
    EXPECT_EQ(formatCrossValidationJson(rs),
              "[\n {\"interpolator\": \"idw\", \"horizon\": \"top\", \"count\": 31, "
              "\"rmse_m\": 0.125, \"max_m\": 0.5, \"seconds\": 0.0015},\n"
              " {\"interpolator\": \"kriging\", \"horizon\": \"base:\\\"X\\\"\", \"count\": 9, "
              "\"rmse_m\": 2, \"max_m\": 3.25, \"seconds\": 1},\n"
              " {\"interpolator\": \"auto\", \"horizon\": \"top\", \"count\": 31, "
              "\"rmse_m\": 0.1, \"max_m\": 0.5, \"seconds\": 0.01, \"chosen\": \"nearest\"},\n"
              " {\"interpolator\": \"auto\", \"horizon\": \"base:Y\", \"count\": 9, "
              "\"rmse_m\": 1.5, \"max_m\": 2, \"seconds\": 0.02, \"chosen\": \"kriging\", "
              "\"method\": \"depth\"}\n]\n");
    EXPECT_EQ(formatCrossValidationJson({}), "[]\n");
    EXPECT_EQ(formatCrossValidationTable(rs),
              "interpolator        horizon    n  rmse_m  max_m  seconds\n"
              "idw                 top       31   0.125  0.500   0.0015\n"
              "kriging             base:\"X\"   9   2.000  3.250   1.0000\n"
              "auto:nearest        top       31   0.100  0.500   0.0100\n"
              "auto:kriging/depth  base:Y     9   1.500  2.000   0.0200\n");
}

// Nested LOOCV of auto: for "top", each held-out hole's surface comes from the kind chosen on
// the other holes alone (chooseInterpolator on them), fitted on them alone. Rebuilt here by
// hand through the public API; also given in the JSON and as a column of the table.
TEST(CrossValidationTest, autoNestedErrorRechoosesWithoutEachHole) {
    auto set = test::syntheticSet(40, 25);
    LayerCakeOptions o;
    o.cellSizeM = 1.0;
    InterpolatorKind kinds[] = {InterpolatorKind::Idw, InterpolatorKind::Auto};
    auto rs = crossValidate(set, o, kinds);
    auto g = gridForBoreholes(set, 1.0, 1.0);
    double sum2 = 0.0, worst = 0.0;
    std::set<InterpolatorKind> chosen;
    for (std::size_t h = 0; h < set.holes.size(); ++h) {
        auto [p, v] = collarsWithout(set, g, h);
        auto io = o.interpolator;
        io.kind = chooseInterpolator(p, v, io);
        chosen.insert(io.kind);
        ScatterInterpolator s(p, v, io);
        double e = s.predict(set.holes[h].x - g.x0, set.holes[h].y - g.y0) - set.holes[h].collarZ;
        sum2 += e * e, worst = std::max(worst, std::abs(e));
    }
    const auto& top = find(rs, "auto", "top");
    EXPECT_NEAR(top.nestedRmseM, std::sqrt(sum2 / 40.0), 1e-9);
    EXPECT_NEAR(top.nestedMaxM, worst, 1e-9);
    EXPECT_GE(top.nestedRmseM, top.rmseM * 0.9); // no better than the choice that saw the folds
    for (const auto& r : rs) {
        EXPECT_EQ(std::isfinite(r.nestedRmseM), r.interpolator == "auto") << r.horizon;
        if (r.interpolator == "auto") {
            EXPECT_GE(r.nestedMaxM, r.nestedRmseM);
        }
    }
    auto json = formatCrossValidationJson(rs);
    EXPECT_NE(json.find("\"nested_rmse_m\": "), std::string::npos);
    auto table = formatCrossValidationTable(rs);
    EXPECT_NE(table.find("nested_rmse_m"), std::string::npos);
    EXPECT_EQ(formatCrossValidationTable({rs.data(), 1}).find("nested"), std::string::npos);
}

// With a top surface (a DEM) the nested check uses the same surface values for every held-out
// hole (read once per hole, never from the worker threads): "top" compares the surface with the
// collars, with no fold to redo, so its nested error is its plain error; deeper horizons are
// still re-chosen without each hole.
TEST(CrossValidationTest, autoNestedErrorWithATopSurface) {
    auto set = test::syntheticSet(30, 26);
    LayerCakeOptions o;
    o.cellSizeM = 1.0;
    std::size_t calls = 0;
    o.topSurface = [&calls](double x, double y) {
        ++calls; // not thread-safe on purpose
        return 20.0 + 1e-3 * (x - 500000.0) + 1e-3 * (y - 5700000.0);
    };
    InterpolatorKind kinds[] = {InterpolatorKind::Auto};
    auto rs = crossValidate(set, o, kinds);
    ASSERT_FALSE(rs.empty());
    EXPECT_EQ(rs[0].horizon, "top");
    EXPECT_DOUBLE_EQ(rs[0].nestedRmseM, rs[0].rmseM);
    EXPECT_DOUBLE_EQ(rs[0].nestedMaxM, rs[0].maxM);
    for (const auto& r : rs)
        EXPECT_TRUE(std::isfinite(r.nestedRmseM)) << r.horizon;
    EXPECT_EQ(calls, set.holes.size()); // once per hole, shared by plain and nested LOOCV
}
