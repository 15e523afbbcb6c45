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
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected " << dataDir();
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
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected " << dataDir();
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
