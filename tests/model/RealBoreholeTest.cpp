// The real East India Dock logs (AGS 4.0 flattened to CSV, ../shared/data/real): lithology
// codes that repeat and contradict each other, shallow trial pits beside 30 m boreholes, a
// zero-thickness stratum, empty legend codes and two holes at one position.
#include "strata/model/CrossValidation.hpp"

#include "model/FlatCsvBoreholes.hpp"
#include "model/ModelTestUtil.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <map>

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
    for (auto kind : {InterpolatorKind::Nearest, InterpolatorKind::Idw, InterpolatorKind::Kriging,
                      InterpolatorKind::Linear}) {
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
                                InterpolatorKind::Kriging, InterpolatorKind::Linear};
    auto rs = crossValidate(set, {}, kinds);
    ASSERT_FALSE(rs.empty());
    for (const auto& r : rs) {
        EXPECT_TRUE(std::isfinite(r.rmseM)) << r.interpolator << " " << r.horizon;
        EXPECT_GE(r.count, 2u);
    }
}

// Auto picks per variable the kind with the lowest LOOCV of its horizon, greedily top-down.
// The top surface is shared by every horizon, so no choice can beat each single kind on each
// horizon: here idw is best for "top" (0.112 m against kriging's 0.119 and linear's 0.126) but
// kriging's top and thickness errors cancel at base:509 (0.096 m against 0.102 for the best kind
// on the idw top; linear throughout gives 0.101, as gdal_grid's linear does).
// What holds: "top" is never worse than any kind, every horizon stays within 7 % of the best
// single kind, and on average over the horizons auto beats each single kind.
TEST(RealBoreholeTest, eastIndiaDockAutoIsNeverWorseThanASingleKind) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    InterpolatorKind kinds[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                InterpolatorKind::Kriging, InterpolatorKind::Linear,
                                InterpolatorKind::Auto};
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        LayerCakeOptions o;
        o.method = method;
        auto rs = crossValidate(set, o, kinds);
        ASSERT_EQ(rs.size() % 5, 0u);
        auto rows = rs.size() / 5; // records by kind, then horizon
        ASSERT_EQ(rows, 15u);
        double mean[5] = {};
        for (std::size_t h = 0; h < rows; ++h) {
            const auto& a = rs[4 * rows + h];
            ASSERT_EQ(a.interpolator, "auto");
            EXPECT_NE(a.chosen, "auto") << a.horizon;
            double best = INFINITY;
            for (std::size_t k = 0; k < 5; ++k) {
                const auto& r = rs[k * rows + h];
                ASSERT_EQ(r.horizon, a.horizon);
                EXPECT_EQ(r.count, a.count) << a.horizon;
                mean[k] += r.rmseM / double(rows);
                if (k < 4)
                    best = std::min(best, r.rmseM);
            }
            if (a.horizon == "top") {
                EXPECT_EQ(a.rmseM, best);
                EXPECT_EQ(a.chosen, "idw");
                // The collars alone: linear gives what gdal_grid -a linear gives on them.
                EXPECT_NEAR(rs[3 * rows + h].rmseM, 0.126, 5e-4);
            }
            EXPECT_LE(a.rmseM, 1.07 * best) << a.horizon << " auto (" << a.chosen << ")";
        }
        for (std::size_t k = 0; k < 4; ++k)
            EXPECT_LT(mean[4], mean[k]) << rs[k * rows].interpolator;
        // The model built with auto uses the same choices and keeps every invariant.
        o.interpolator.kind = InterpolatorKind::Auto;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        // One fit per variable (top first), one record per horizon known at >= 2 holes.
        auto fits = test::fitsByHorizon(r);
        for (std::size_t h = 0; h < rows; ++h) {
            const auto& a = rs[4 * rows + h];
            ASSERT_TRUE(fits.count(a.horizon)) << a.horizon;
            const auto& f = *fits.at(a.horizon);
            EXPECT_NE(f.chosen, InterpolatorKind::Auto) << f.variable;
            EXPECT_EQ(interpolatorName(f.chosen), a.chosen) << a.horizon;
            EXPECT_EQ(h == 0 ? "" : horizonMethodName(f.method), a.method) << a.horizon;
        }
    }
}

// Auto also chooses per unit between the thickness and the depth of its base: thickness wins
// the shallow horizons (base:104, base:105), depth the deep ones (base:404, base:201), whatever
// options.method says; that only breaks ties (base:509, the first unit, where both are equal).
// Against auto without that choice (the previous bench run, out/bench/gdal_compare, 3 decimals)
// no horizon is worse, and auto is now clearly below gdal_grid's best method per horizon on 13
// of 15 (not on top and base:509, within 1 mm of it); it was 10 (thickness) and 11 (depth).
// Linear among auto's kinds keeps that count at 13 (on the idw top no kind reaches gdal's
// 0.101 at base:509) but wins base:105, base:502 and base:403 (0.120, 6.184 and 6.521 m,
// against 0.120-0.125, 6.48-6.66 and 7.03-7.11 m before), whatever options.method says.
TEST(RealBoreholeTest, eastIndiaDockAutoChoosesThicknessOrDepthPerUnit) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    const std::map<std::string, std::array<double, 3>> previous{
        // horizon: auto thickness, auto depth (kind only), best gdal_grid method
        {"top", {0.112, 0.112, 0.112}},      {"base:509", {0.102, 0.102, 0.101}},
        {"base:104", {0.114, 0.118, 0.118}}, {"base:105", {0.120, 0.125, 0.124}},
        {"base:102", {5.549, 5.533, 6.031}}, {"base:504", {5.520, 5.512, 6.030}},
        {"base:211", {6.086, 6.064, 6.620}}, {"base:404", {5.153, 3.494, 3.878}},
        {"base:430", {5.170, 3.467, 3.848}}, {"base:201", {5.549, 3.827, 4.480}},
        {"base:207", {6.672, 6.483, 7.344}}, {"base:502", {6.661, 6.479, 7.337}},
        {"base:520", {6.649, 6.488, 7.311}}, {"base:412", {6.512, 6.545, 7.418}},
        {"base:403", {7.030, 7.105, 8.166}}};
    InterpolatorKind kinds[] = {InterpolatorKind::Auto};
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        LayerCakeOptions o;
        o.method = method;
        auto rs = crossValidate(set, o, kinds);
        ASSERT_EQ(rs.size(), previous.size());
        std::map<std::string, std::string> chose, kind;
        std::size_t notWorse = 0, belowGdal = 0;
        for (const auto& a : rs) {
            chose[a.horizon] = a.method;
            kind[a.horizon] = a.chosen;
            const auto& p = previous.at(a.horizon);
            notWorse += a.rmseM <= p[method == HorizonMethod::Depth] + 5e-4;
            belowGdal += a.rmseM < p[2] - 5e-4;
        }
        EXPECT_EQ(notWorse, rs.size());
        EXPECT_EQ(belowGdal, 13u);
        EXPECT_EQ(chose["top"], "");
        EXPECT_EQ(chose["base:509"], horizonMethodName(method)); // a tie
        EXPECT_EQ(chose["base:104"], "thickness");
        EXPECT_EQ(chose["base:105"], "thickness");
        EXPECT_EQ(chose["base:404"], "depth");
        EXPECT_EQ(chose["base:201"], "depth");
        EXPECT_EQ(kind["top"], "idw");
        EXPECT_EQ(kind["base:509"], "idw");
        for (const char* h : {"base:105", "base:502", "base:403"})
            EXPECT_EQ(kind[h], "linear") << h;
        // The model uses the same choices, each variable named by its method, and keeps every
        // invariant with thicknesses and depths mixed.
        o.interpolator.kind = InterpolatorKind::Auto;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        auto fits = test::fitsByHorizon(r);
        for (const auto& a : rs) {
            ASSERT_TRUE(fits.count(a.horizon)) << a.horizon;
            const auto& f = *fits.at(a.horizon);
            EXPECT_EQ(interpolatorName(f.chosen), a.chosen) << a.horizon;
            if (a.horizon == "top")
                continue;
            EXPECT_EQ(horizonMethodName(f.method), a.method) << a.horizon;
            EXPECT_EQ(f.variable, a.method + ":" + a.horizon.substr(5));
        }
    }
}
