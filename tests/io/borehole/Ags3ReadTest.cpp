// AGS 3.1 files: **GROUP / *HEADING syntax, headings running over two lines, <UNITS> rows,
// <CONT> rows that continue a split description, CRLF, quoted commas and quotes, negative
// ground level, zero-thickness strata, empty legend codes, gaps.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

using test::errorOf;
using test::hole;
using test::kTolM;

std::filesystem::path siteFile() { return test::boreholeTestData() / "site_ags31.ags"; }

TEST(Ags3Read, DetectsTheFormat) {
    EXPECT_EQ(detectBoreholeFormat(siteFile()), BoreholeFormat::Ags3);
}

TEST(Ags3Read, ReadsHolesPositionsAndGroundLevels) {
    auto set = readBoreholes(siteFile());
    EXPECT_EQ(set.srs, "EPSG:27700");
    ASSERT_EQ(set.holes.size(), 3u);
    EXPECT_EQ(set.holes[0].id, "BH01"); // file order
    const auto& bh2 = hole(set, "BH02");
    EXPECT_DOUBLE_EQ(bh2.x, 556290.5);
    EXPECT_DOUBLE_EQ(bh2.y, 177795.25);
    EXPECT_DOUBLE_EQ(bh2.collarZ, -1.35); // on the foreshore: below datum
    EXPECT_EQ(bh2.source, siteFile().string() + ":25");
}

TEST(Ags3Read, ContinuationRowsJoinTheirFieldsToTheRowAbove) {
    auto set = readBoreholes(siteFile());
    const auto& bh1 = hole(set, "BH01");
    ASSERT_EQ(bh1.intervals.size(), 5u);
    // The GEOL_LEG / GEOL_GEOL of the split row come from its <CONT> row.
    EXPECT_EQ(bh1.intervals[2].unit, "RTD");
    EXPECT_NEAR(bh1.intervals[2].topDepthM, 6.5, kTolM);
    EXPECT_NEAR(bh1.intervals[2].baseDepthM, 9.8, kTolM);
    EXPECT_EQ(bh1.intervals[2].source, siteFile().string() + ":33");
    const auto& bh2 = hole(set, "BH02");
    ASSERT_EQ(bh2.intervals.size(), 4u);
    EXPECT_EQ(bh2.intervals[3].unit, "CK");
}

TEST(Ags3Read, KeepsZeroThicknessStrataEmptyCodesAndGaps) {
    auto set = readBoreholes(siteFile());
    const auto& bh1 = hole(set, "BH01");
    // 9.80-9.80 peat band: kept, sorted before the chalk that starts at the same depth.
    EXPECT_NEAR(bh1.intervals[3].topDepthM, 9.8, kTolM);
    EXPECT_NEAR(bh1.intervals[3].baseDepthM, 9.8, kTolM);
    EXPECT_EQ(bh1.intervals[3].unit, "ALV");
    EXPECT_EQ(bh1.intervals[4].unit, "CK");
    const auto& bh2 = hole(set, "BH02");
    EXPECT_EQ(bh2.intervals[0].unit, ""); // no legend code, no geology: unknown
    EXPECT_NEAR(bh2.intervals[1].baseDepthM, 3.2, kTolM);
    EXPECT_NEAR(bh2.intervals[2].topDepthM, 4.0, kTolM); // 3.20-4.00 m stays a gap
}

TEST(Ags3Read, UnitIsGeologyWhenFilledElseLegendNamedThroughAbbr) {
    auto set = readBoreholes(siteFile());
    const auto& tp1 = hole(set, "TP01");
    ASSERT_EQ(tp1.intervals.size(), 2u);
    EXPECT_EQ(tp1.intervals[0].unit, "001"); // GEOL_GEOL empty: the legend code
    EXPECT_EQ(tp1.intervals[1].unit, "MG");
    ASSERT_EQ(set.units.size(), 5u); // MG ALV RTD CK 001
    EXPECT_EQ(set.units.at("CK").name, "Chalk Group");
    EXPECT_EQ(set.units.at("CK").code, "CK");
    EXPECT_EQ(set.units.at("001").name, "TOPSOIL");
    EXPECT_FALSE(set.units.contains(""));

    BoreholeReadOptions legendOnly;
    legendOnly.agsUnit = AgsUnitSource::Legend;
    auto byLegend = readBoreholes(siteFile(), legendOnly);
    EXPECT_EQ(hole(byLegend, "BH01").intervals[4].unit, "801");
    EXPECT_EQ(byLegend.units.at("801").name, "CHALK");
}

TEST(Ags3Read, SrsOptionOverridesTheBritishNationalGrid) {
    BoreholeReadOptions o;
    o.srs = "EPSG:29903";
    EXPECT_EQ(readBoreholes(siteFile(), o).srs, "EPSG:29903");
}

TEST(Ags3Read, FeetAreConvertedToMetres) {
    test::TempDir dir("ags3_feet");
    auto path = dir / "feet.ags";
    test::writeFile(path, "\"**HOLE\"\r\n"
                          "\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\",\"*HOLE_GL\"\r\n"
                          "\"<UNITS>\",\"ft\",\"ft\",\"ft\"\r\n"
                          "\"A\",\"1000\",\"2000\",\"10\"\r\n"
                          "\r\n"
                          "\"**GEOL\"\r\n"
                          "\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\",\"*GEOL_LEG\"\r\n"
                          "\"<UNITS>\",\"ft\",\"ft\",\"\"\r\n"
                          "\"A\",\"0\",\"10\",\"CLAY\"\r\n");
    auto set = readBoreholes(path);
    const auto& a = hole(set, "A");
    EXPECT_DOUBLE_EQ(a.x, 1000.0); // x, y stay in the SRS's units
    EXPECT_NEAR(a.collarZ, 3.048, kTolM);
    EXPECT_NEAR(a.intervals[0].baseDepthM, 3.048, kTolM);
}

TEST(Ags3Read, RejectsBadRows) {
    test::TempDir dir("ags3_bad");
    auto path = dir / "bad.ags";
    const std::string hole = "\"**HOLE\"\n\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\",\"*HOLE_GL\","
                             "\"*HOLE_INCL\"\n\"<UNITS>\",\"m\",\"m\",\"m\",\"deg\"\n";
    const std::string geol =
        "\"**GEOL\"\n\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\",\"*GEOL_LEG\"\n";
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {"\"**HOLE\"\n\"<CONT>\",\"x\"\n", ":2: <CONT> row in group HOLE does not follow"},
        {"\"**HOLE\"\n\"A\",\"1\"\n", ":2: data row in group HOLE before its HEADING row"},
        {"\"*HOLE_ID\"\n", ":1: line before the first group"},
        {hole + "\"A\",\"1\",\"2\",\"3\",\"90\"\n" + geol + "\"A\",\"0\",\"two\",\"X\"\n",
         ":7: borehole 'A': GEOL_BASE = 'two' is not a number"},
        {hole + "\"A\",\"1\",\"2\",\"3\",\"90\",\"extra\"\n",
         ":4: row has 6 fields but group HOLE has 5 headings (line 2)"},
    };
    BoreholeReadOptions ags3;
    ags3.format = BoreholeFormat::Ags3;
    for (const auto& c : cases) {
        test::writeFile(path, c.text);
        auto m = errorOf<ParseError>([&] { readBoreholes(path, ags3); });
        EXPECT_NE(m.find(path.string() + c.expect), std::string::npos) << m;
    }
}

} // namespace
} // namespace strata::io
