// Stiff cases of the layer-cake builder (issue 4): collinear boreholes, two logs in one cell,
// a unit in a single borehole, one borehole, thousands of boreholes, coordinates near 1e7 m,
// contradictory and repeated orders.
#include "strata/model/LayerCake.hpp"
#include "strata/util/Error.hpp"

#include "model/ModelTestUtil.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace strata;
using namespace strata::model;
using strata::model::test::hole;
using strata::model::test::kAll;
using strata::model::test::optionsFor;

namespace {

std::size_t countKind(const LayerCakeResult& r, WarningKind kind) {
    return std::size_t(std::count_if(r.warnings.begin(), r.warnings.end(),
                                     [&](auto& w) { return w.kind == kind; }));
}
} // namespace

TEST(LayerCakeStiffTest, collinearBoreholesNeverGiveNaN) {
    field::BoreholeSet set;
    for (int k = 0; k < 25; ++k) {
        double a = 1.0 + std::sin(k * 0.7), b = 4.0 + std::cos(k * 0.4);
        set.holes.push_back(hole("L" + std::to_string(k), 1000.0 + 40.0 * k, 2000.0 + 30.0 * k,
                                 12.0 + 0.1 * k, {{0, a, "A"}, {a, a + b, "B"}, {a + b, 20, "C"}}));
    }
    for (auto kind : kAll) {
        auto r = buildLayerCake(set, optionsFor(kind, 20.0));
        SCOPED_TRACE(std::string(interpolatorName(kind)));
        test::expectHorizonsNeverCross(r); // validate() rejects any non-finite top
        test::expectExactAtBoreholes(r, set);
    }
}

TEST(LayerCakeStiffTest, twoBoreholesInOneCellKeepTheDeeperLogWithAWarning) {
    field::BoreholeSet set;
    set.holes = {hole("SHALLOW", 3, 3, 5.6, {{0, 10.8, "MG"}}),
                 hole("DEEP", 4, 4, 5.6, {{0, 11.4, "MG"}, {11.4, 30.05, "LC"}}),
                 hole("FAR", 95, 95, 6.0, {{0, 5, "MG"}, {5, 20, "LC"}})};
    auto r = buildLayerCake(set, optionsFor(InterpolatorKind::Kriging, 10.0));
    ASSERT_EQ(countKind(r, WarningKind::SameCell), 1u);
    const auto& w = r.warnings.back();
    EXPECT_EQ(w.boreholes, (std::vector<std::string>{"DEEP", "SHALLOW"}));
    EXPECT_NE(w.message.find("different logs"), std::string::npos) << w.message;
    EXPECT_EQ(r.boreholesUsed, (std::vector<std::string>{"DEEP", "FAR"}));
    EXPECT_EQ(r.grid.sample({3, 3, 5.6 - 20.0}), 2); // DEEP's clay, not SHALLOW's end
    test::expectExactAtBoreholes(r, set);
    // The same positions and the same log: a duplicate, still only a warning.
    set.holes[0] = set.holes[1];
    set.holes[0].id = "COPY";
    r = buildLayerCake(set, optionsFor(InterpolatorKind::Kriging, 10.0));
    ASSERT_EQ(countKind(r, WarningKind::SameCell), 1u);
    EXPECT_NE(r.warnings.back().message.find("duplicate"), std::string::npos);
}

TEST(LayerCakeStiffTest, aUnitInASingleBoreholeIsALensThatPinchesOut) {
    auto set = test::syntheticSet(80, 12);
    auto& mid = set.holes[40];
    // Put a 3 m lens L between A and B in one hole, pushing B and C down.
    double a = mid.intervals.size() == 3 ? mid.intervals[0].baseDepthM : 0.0;
    for (auto& iv : mid.intervals)
        if (iv.unit != "A")
            iv.topDepthM += 3.0, iv.baseDepthM += 3.0;
    mid.intervals.push_back({a, a + 3.0, "L", ""});
    std::sort(mid.intervals.begin(), mid.intervals.end(),
              [](auto& p, auto& q) { return p.topDepthM < q.topDepthM; });
    auto r = buildLayerCake(set, optionsFor(InterpolatorKind::Kriging, 25.0));
    EXPECT_EQ(r.column.units, (std::vector<std::string>{"A", "L", "B", "C"}));
    test::expectHorizonsNeverCross(r);
    test::expectExactAtBoreholes(r, set);
    auto lId = r.grid.materials().findByCode("L").value();
    std::size_t cellsWithL = 0;
    for (std::uint64_t c = 0; c < r.grid.cellCount(); ++c) {
        auto s = r.grid.stack(c);
        if (std::find(s.material.begin(), s.material.end(), lId) != s.material.end())
            ++cellsWithL;
    }
    EXPECT_GE(cellsWithL, 1u);
    EXPECT_LT(cellsWithL, r.grid.cellCount() / 4); // it pinches out towards the other holes
}

TEST(LayerCakeStiffTest, oneBoreholeGivesConstantSurfaces) {
    field::BoreholeSet set;
    set.holes = {hole("ONLY", 1234.5, 6789.5, 8.0, {{0, 2, "A"}, {2, 5, "B"}, {5, 9, "C"}})};
    for (auto kind : kAll) {
        auto o = optionsFor(kind, 5.0);
        o.marginM = 20.0;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        auto ref = r.grid.stack(std::uint64_t(0));
        ASSERT_EQ(ref.size(), 3u);
        for (std::uint64_t c = 0; c < r.grid.cellCount(); ++c) {
            auto s = r.grid.stack(c);
            ASSERT_EQ(s.size(), ref.size());
            for (std::size_t k = 0; k < s.size(); ++k) {
                EXPECT_EQ(s.material[k], ref.material[k]);
                EXPECT_FLOAT_EQ(s.top[k], ref.top[k]);
            }
        }
        EXPECT_FLOAT_EQ(ref.top[2], 9.0f); // ground, 9 m above the base at -1 m
        EXPECT_FLOAT_EQ(ref.top[1], 7.0f); // base of A at 2 m depth
    }
}

// Thousands of boreholes: the k-d tree keeps this near-linear (an O(n^2) search would take
// minutes at this size under the sanitizers); no timing is asserted.
TEST(LayerCakeStiffTest, fiveThousandBoreholesBuild) {
    auto set = test::syntheticSet(5000, 13);
    for (auto kind : {InterpolatorKind::Idw, InterpolatorKind::Kriging}) {
        auto r = buildLayerCake(set, optionsFor(kind, 40.0));
        test::expectHorizonsNeverCross(r);
        EXPECT_GT(r.boreholesUsed.size(), 1500u);
    }
}

TEST(LayerCakeStiffTest, coordinatesNear1e7MetresGiveTheSameModelAsNearZero) {
    auto nearZero = test::syntheticSet(120, 14, 0.0, 0.0, 400.0);
    auto far = nearZero;
    for (auto& h : far.holes)
        h.x += 1e7, h.y += 1e7;
    for (auto kind : kAll) {
        auto a = buildLayerCake(nearZero, optionsFor(kind, 4.0));
        auto b = buildLayerCake(far, optionsFor(kind, 4.0));
        SCOPED_TRACE(std::string(interpolatorName(kind)));
        test::expectExactAtBoreholes(b, far);
        ASSERT_EQ(a.grid.cellCount(), b.grid.cellCount());
        EXPECT_EQ(b.grid.grid().x0, a.grid.grid().x0 + 1e7);
        double worst = 0.0;
        for (std::uint64_t c = 0; c < a.grid.cellCount(); ++c) {
            auto s = a.grid.stack(c), t = b.grid.stack(c);
            ASSERT_EQ(s.size(), t.size()) << c;
            for (std::size_t k = 0; k < s.size(); ++k)
                worst = std::max(worst, double(std::abs(s.top[k] - t.top[k])));
        }
        EXPECT_LT(worst, 1e-3); // metres
    }
}

TEST(LayerCakeStiffTest, contradictoryOrdersWarnAndStrictOrderFails) {
    field::BoreholeSet set;
    set.holes = {hole("H1", 0, 0, 10, {{0, 2, "X"}, {2, 6, "Y"}, {6, 9, "Z"}}),
                 hole("H2", 50, 0, 10, {{0, 3, "X"}, {3, 5, "Y"}, {5, 9, "Z"}}),
                 hole("H3", 0, 50, 10, {{0, 2, "Y"}, {2, 4, "X"}, {4, 9, "Z"}})};
    auto o = optionsFor(InterpolatorKind::Idw, 5.0);
    auto r = buildLayerCake(set, o);
    EXPECT_EQ(countKind(r, WarningKind::OrderContradiction), 1u);
    EXPECT_EQ(r.warnings.front().boreholes, std::vector<std::string>{"H3"});
    test::expectHorizonsNeverCross(r);
    test::expectExactAtBoreholes(r, set); // H3's cell keeps its own order
    o.column.strictOrder = true;
    EXPECT_THROW(buildLayerCake(set, o), ValueError);
}

TEST(LayerCakeStiffTest, repeatedLayersKeepTheirTotalThicknessInTheModel) {
    field::BoreholeSet set;
    set.holes = {hole("R", 0, 0, 10, {{0, 3, "X"}, {3, 4, "Y"}, {4, 6, "X"}, {6, 10, "Z"}}),
                 hole("N", 30, 0, 10, {{0, 5, "X"}, {5, 6, "Y"}, {6, 10, "Z"}})};
    auto r = buildLayerCake(set, optionsFor(InterpolatorKind::Nearest, 10.0));
    EXPECT_EQ(r.column.units, (std::vector<std::string>{"X", "Y", "Z"}));
    EXPECT_EQ(countKind(r, WarningKind::OrderContradiction), 1u);
    test::expectExactAtBoreholes(r, set);
    // Beside R (nearest neighbour: R's values) X is 5 m thick, Y 1 m: the totals of R.
    EXPECT_EQ(r.grid.sample({-5, 5, 10 - 4.5}), 1);
    EXPECT_EQ(r.grid.sample({-5, 5, 10 - 5.5}), 2);
    EXPECT_EQ(r.grid.sample({-5, 5, 10 - 6.5}), 3);
}
