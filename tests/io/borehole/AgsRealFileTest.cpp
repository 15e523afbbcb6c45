// The real AGS 4 file of East India Dock (BGS, OGL) reads with default options, and the AGS
// reader and the CSV reader agree on the same data flattened to collars.csv / intervals.csv.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace strata::io {
namespace {

using test::hole;
using test::kTolM;

std::filesystem::path dockDir() { return test::realData() / "ags4_london_east_india_dock"; }

#define REQUIRE_REAL_DATA()                                                                   \
    if (!std::filesystem::exists(dockDir() / "east_india_dock.ags"))                               \
    FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected " << dockDir()

TEST(AgsRealFile, EastIndiaDockReadsWithDefaultOptions) {
    REQUIRE_REAL_DATA();
    auto set = readBoreholes(dockDir() / "east_india_dock.ags");
    EXPECT_EQ(set.srs, "EPSG:27700");
    ASSERT_EQ(set.holes.size(), 31u);
    std::size_t intervals = 0, unknown = 0, zeroThickness = 0;
    for (const auto& h : set.holes) {
        intervals += h.intervals.size();
        for (const auto& v : h.intervals) {
            unknown += v.unit.empty();
            zeroThickness += v.baseDepthM == v.topDepthM;
        }
    }
    EXPECT_EQ(intervals, 196u);
    EXPECT_EQ(unknown, 9u);
    EXPECT_EQ(zeroThickness, 1u);
    EXPECT_EQ(set.units.size(), 16u);
    EXPECT_EQ(set.units.at("102").name, "MADE GROUND");
    EXPECT_EQ(set.units.at("430").name, "SAND and GRAVEL");

    const auto& h104 = hole(set, "13602104");
    EXPECT_DOUBLE_EQ(h104.x, 538690.0);
    EXPECT_DOUBLE_EQ(h104.y, 181060.0);
    EXPECT_DOUBLE_EQ(h104.collarZ, 5.60);
    bool found = false;
    for (const auto& v : h104.intervals)
        found |= std::abs(v.topDepthM - 25.4) < kTolM && std::abs(v.baseDepthM - 25.4) < kTolM;
    EXPECT_TRUE(found) << "the 25.40-25.40 m stratum of 13602104 is kept";

    // Holes sharing a collar position (re-drilled boreholes next to trial pits): kept.
    std::map<std::pair<double, double>, int> perPosition;
    for (const auto& h : set.holes)
        ++perPosition[{h.x, h.y}];
    EXPECT_EQ(perPosition.size(), 25u);
    EXPECT_EQ((perPosition[{538690.0, 181060.0}]), 3); // 13602103, 13602104, 13602146
}

TEST(AgsRealFile, AgsAndFlattenedCsvAgree) {
    REQUIRE_REAL_DATA();
    auto ags = readBoreholes(dockDir() / "east_india_dock.ags");
    BoreholeReadOptions o;
    o.srs = "EPSG:27700";
    auto csv = readBoreholes(dockDir() / "collars.csv", dockDir() / "intervals.csv", o);
    EXPECT_EQ(csv.srs, ags.srs);
    ASSERT_EQ(csv.holes.size(), ags.holes.size());
    for (std::size_t k = 0; k < ags.holes.size(); ++k) {
        const auto& a = ags.holes[k];
        const auto& c = csv.holes[k];
        EXPECT_EQ(c.id, a.id);
        EXPECT_DOUBLE_EQ(c.x, a.x) << a.id;
        EXPECT_DOUBLE_EQ(c.y, a.y) << a.id;
        EXPECT_DOUBLE_EQ(c.collarZ, a.collarZ) << a.id;
        ASSERT_EQ(c.intervals.size(), a.intervals.size()) << a.id;
        for (std::size_t i = 0; i < a.intervals.size(); ++i) {
            EXPECT_DOUBLE_EQ(c.intervals[i].topDepthM, a.intervals[i].topDepthM) << a.id;
            EXPECT_DOUBLE_EQ(c.intervals[i].baseDepthM, a.intervals[i].baseDepthM) << a.id;
            EXPECT_EQ(c.intervals[i].unit, a.intervals[i].unit) << a.id << " " << i;
        }
    }
    EXPECT_EQ(csv.units, ags.units); // legend_name of the CSV = ABBR_DESC of the AGS file
}

} // namespace
} // namespace strata::io
