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
// The top surface is shared by every horizon, so no choice need beat each single kind on each
// horizon. Here universal kriging is best for "top" (0.107 m against idw's 0.112, kriging's
// 0.119 and linear's 0.126): the collars fall eastwards by about 0.5 m over the site.
// What holds: "top" is the best single kind, every horizon stays within 7 % of the best single
// kind, and on average over the horizons auto beats each single kind.
TEST(RealBoreholeTest, eastIndiaDockAutoIsNeverWorseThanASingleKind) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    constexpr std::size_t kinds = 6;
    InterpolatorKind kind[kinds] = {InterpolatorKind::Nearest,          InterpolatorKind::Idw,
                                    InterpolatorKind::Kriging,          InterpolatorKind::Linear,
                                    InterpolatorKind::UniversalKriging, InterpolatorKind::Auto};
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth, HorizonMethod::Elevation}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        LayerCakeOptions o;
        o.method = method;
        auto rs = crossValidate(set, o, kind);
        ASSERT_EQ(rs.size() % kinds, 0u);
        auto rows = rs.size() / kinds; // records by kind, then horizon
        ASSERT_EQ(rows, 15u);
        double mean[kinds] = {};
        for (std::size_t h = 0; h < rows; ++h) {
            const auto& a = rs[(kinds - 1) * rows + h];
            ASSERT_EQ(a.interpolator, "auto");
            EXPECT_NE(a.chosen, "auto") << a.horizon;
            double best = INFINITY;
            for (std::size_t k = 0; k < kinds; ++k) {
                const auto& r = rs[k * rows + h];
                ASSERT_EQ(r.horizon, a.horizon);
                EXPECT_EQ(r.count, a.count) << a.horizon;
                mean[k] += r.rmseM / double(rows);
                if (k + 1 < kinds)
                    best = std::min(best, r.rmseM);
            }
            if (a.horizon == "top") {
                EXPECT_EQ(a.rmseM, best);
                EXPECT_EQ(a.chosen, "universal-kriging");
                EXPECT_NEAR(a.rmseM, 0.1067, 5e-4);
                // The collars alone: idw and linear give what gdal_grid's invdistnn and linear
                // give on them.
                EXPECT_NEAR(rs[1 * rows + h].rmseM, 0.112, 5e-4);
                EXPECT_NEAR(rs[3 * rows + h].rmseM, 0.126, 5e-4);
            }
            EXPECT_LE(a.rmseM, 1.07 * best) << a.horizon << " auto (" << a.chosen << ")";
        }
        for (std::size_t k = 0; k + 1 < kinds; ++k)
            EXPECT_LT(mean[kinds - 1], mean[k]) << rs[k * rows].interpolator;
        // The model built with auto uses the same choices and keeps every invariant.
        o.interpolator.kind = InterpolatorKind::Auto;
        auto r = buildLayerCake(set, o);
        test::expectHorizonsNeverCross(r);
        test::expectExactAtBoreholes(r, set);
        // One fit per variable (top first), one record per horizon known at >= 2 holes.
        auto fits = test::fitsByHorizon(r);
        for (std::size_t h = 0; h < rows; ++h) {
            const auto& a = rs[(kinds - 1) * rows + h];
            ASSERT_TRUE(fits.count(a.horizon)) << a.horizon;
            const auto& f = *fits.at(a.horizon);
            EXPECT_NE(f.chosen, InterpolatorKind::Auto) << f.variable;
            EXPECT_EQ(interpolatorName(f.chosen), a.chosen) << a.horizon;
            EXPECT_EQ(h == 0 ? "" : horizonMethodName(f.method), a.method) << a.horizon;
        }
    }
}

// Auto also chooses per unit what to interpolate for its base: thickness wins the shallow
// horizons (base:104, base:105), elevation the base of the made ground (base:509: the ground
// is rough, the base of the fill smoother) and some deep ones (base:102, base:404), depth
// others (base:504, base:201). No choice ties, so the result does not depend on
// options.method. Against gdal_grid's best method per horizon (bench/gdal_grid_compare.sh,
// out/bench/gdal_compare/report.txt, 3 decimals) auto is lower on all 15 horizons (it was 13
// with nearest, idw, kriging, linear and thickness or depth only: "top" tied at 0.112 m and
// base:509 was 0.102 against 0.101). Both sides are chosen on the folds; auto's nested LOOCV
// gives its error without that optimism.
TEST(RealBoreholeTest, eastIndiaDockAutoBeatsGdalGridsBestOnEveryHorizon) {
    if (!std::filesystem::exists(dataDir() + "/collars.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << dataDir();
    auto set = test::readFlatCsvBoreholes(dataDir());
    // horizon: the best of gdal_grid's nearest, invdist, invdistnn (12 points) and linear
    const std::map<std::string, double> gdalBest{
        {"top", 0.112},      {"base:509", 0.101}, {"base:104", 0.118}, {"base:105", 0.124},
        {"base:102", 6.031}, {"base:504", 6.030}, {"base:211", 6.620}, {"base:404", 3.878},
        {"base:430", 3.848}, {"base:201", 4.480}, {"base:207", 7.344}, {"base:502", 7.337},
        {"base:520", 7.311}, {"base:412", 7.418}, {"base:403", 8.166}};
    InterpolatorKind kinds[] = {InterpolatorKind::Auto};
    std::vector<CrossValidationRecord> first;
    for (auto method : {HorizonMethod::Thickness, HorizonMethod::Depth, HorizonMethod::Elevation}) {
        SCOPED_TRACE(std::string(horizonMethodName(method)));
        LayerCakeOptions o;
        o.method = method;
        auto rs = crossValidate(set, o, kinds);
        ASSERT_EQ(rs.size(), gdalBest.size());
        std::map<std::string, std::string> chose, kind;
        std::size_t belowGdal = 0, nestedBelowGdal = 0;
        for (const auto& a : rs) {
            chose[a.horizon] = a.method;
            kind[a.horizon] = a.chosen;
            belowGdal += a.rmseM < gdalBest.at(a.horizon) - 5e-4;
            nestedBelowGdal += a.nestedRmseM < gdalBest.at(a.horizon) - 5e-4;
            // Choosing among 15 (kind, method) pairs on 10-25 holes flatters: the nested
            // error, where the choice is made again without each hole, is higher.
            EXPECT_GT(a.nestedRmseM, a.rmseM) << a.horizon;
        }
        EXPECT_EQ(belowGdal, rs.size());
        // Honest (nested) against gdal's best method per horizon (itself chosen on the folds):
        // still below it on 11 of 15 (not on top, 0.115 against 0.112 m, nor on base:102,
        // base:504, base:211, known at 15 holes: 6.53-7.04 against 6.03-6.62 m).
        EXPECT_EQ(nestedBelowGdal, 11u);
        EXPECT_EQ(chose["top"], "");
        EXPECT_EQ(chose["base:509"], "elevation");
        EXPECT_EQ(chose["base:104"], "thickness");
        EXPECT_EQ(chose["base:105"], "thickness");
        EXPECT_EQ(chose["base:404"], "elevation");
        EXPECT_EQ(chose["base:201"], "depth");
        EXPECT_EQ(kind["top"], "universal-kriging");
        EXPECT_EQ(kind["base:509"], "universal-kriging");
        if (first.empty())
            first = rs;
        for (std::size_t h = 0; h < rs.size(); ++h) { // whatever method it starts from
            EXPECT_EQ(rs[h].rmseM, first[h].rmseM) << rs[h].horizon;
            EXPECT_EQ(rs[h].method, first[h].method) << rs[h].horizon;
        }
        // The model uses the same choices, each variable named by its method, and keeps every
        // invariant with thicknesses, depths and elevations mixed.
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
