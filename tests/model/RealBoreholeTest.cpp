// The real East India Dock logs (AGS 4.0 flattened to CSV, ../shared/data/real): lithology
// codes that repeat and contradict each other, shallow trial pits beside 30 m boreholes, a
// zero-thickness stratum, empty legend codes and two holes at one position.
#include "strata/model/CrossValidation.hpp"

#include "model/FlatCsvBoreholes.hpp"
#include "model/ModelTestUtil.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace strata;
using namespace strata::model;

namespace {
std::string dataDir() { return std::string(STRATA_REAL_DATA_DIR) + "/ags4_london_east_india_dock"; }
} // namespace

TEST(RealBoreholeTest, eastIndiaDockBuildsWithDefaultOptions) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    ASSERT_EQ(set.holes.size(), 31u);
    for (auto kind :
         {InterpolatorKind::Nearest, InterpolatorKind::Idw, InterpolatorKind::Kriging}) {
        LayerCakeOptions o;
        o.interpolator.kind = kind;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        // 13602103 (10.8 m) and 13602104 (30.05 m) share a position: the deeper one is kept.
        bool found = false;
        for (const auto& w : r.warnings)
            if (w.kind == WarningKind::SameCell && w.boreholes.front() == "13602104" &&
                w.boreholes.back() == "13602103")
                found = true;
        EXPECT_TRUE(found);
        // MADE GROUND (102) above Silty sandy CLAY (207) above Silty SAND (403); Silty CLAY
        // (202) is logged both above 207 and at the bottom of most boreholes: it goes low.
        auto at = [&](const char* code) {
            return std::find(r.column.units.begin(), r.column.units.end(), code) -
                   r.column.units.begin();
        };
        EXPECT_LT(at("102"), at("207"));
        EXPECT_LT(at("207"), at("403"));
        EXPECT_LT(at("403"), at("202"));
        EXPECT_TRUE(r.column.isExact);
    }
}

TEST(RealBoreholeTest, eastIndiaDockCrossValidates) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    InterpolatorKind kinds[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                InterpolatorKind::Kriging};
    auto rs = crossValidate(set, {}, kinds);
    ASSERT_FALSE(rs.empty());
    for (const auto& r : rs) {
        EXPECT_TRUE(std::isfinite(r.rmseM)) << r.interpolator << " " << r.horizon;
        EXPECT_GE(r.count, 2u);
    }
}

// Auto picks per variable the kind with the lowest LOOCV of its horizon, greedily top-down.
// The top surface is shared by every horizon, so no choice can beat each single kind on each
// horizon: here idw is best for "top" (0.112 m against kriging's 0.119) but kriging's top and
// thickness errors cancel at base:509 (0.096 m against 0.102 for the best kind on the idw top).
// What holds: "top" is never worse than any kind, every horizon stays within 7 % of the best
// single kind, and on average over the horizons auto beats each single kind.
TEST(RealBoreholeTest, eastIndiaDockAutoIsNeverWorseThanASingleKind) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    InterpolatorKind kinds[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                InterpolatorKind::Kriging, InterpolatorKind::Auto};
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        LayerCakeOptions o;
        o.method = method;
        auto rs = crossValidate(set, o, kinds);
        ASSERT_EQ(rs.size() % 4, 0u);
        auto rows = rs.size() / 4; // records by kind, then horizon
        ASSERT_EQ(rows, 15u);
        double mean[4] = {};
        for (std::size_t h = 0; h < rows; ++h) {
            const auto& a = rs[3 * rows + h];
            ASSERT_EQ(a.interpolator, "auto");
            EXPECT_NE(a.chosen, "auto") << a.horizon;
            double best = INFINITY;
            for (std::size_t k = 0; k < 4; ++k) {
                const auto& r = rs[k * rows + h];
                ASSERT_EQ(r.horizon, a.horizon);
                EXPECT_EQ(r.count, a.count) << a.horizon;
                mean[k] += r.rmseM / double(rows);
                if (k < 3)
                    best = std::min(best, r.rmseM);
            }
            if (a.horizon == "top") {
                EXPECT_EQ(a.rmseM, best);
                EXPECT_EQ(a.chosen, "idw");
            }
            EXPECT_LE(a.rmseM, 1.07 * best) << a.horizon << " auto (" << a.chosen << ")";
        }
        for (std::size_t k = 0; k < 3; ++k)
            EXPECT_LT(mean[3], mean[k]) << rs[k * rows].interpolator;
        // The model built with auto uses the same choices and keeps every invariant.
        o.interpolator.kind = InterpolatorKind::Auto;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        for (const auto& f : r.fits)
            EXPECT_NE(f.chosen, InterpolatorKind::Auto) << f.variable;
        EXPECT_EQ(interpolatorName(r.fits.front().chosen), rs[3 * rows].chosen);
    }
}
