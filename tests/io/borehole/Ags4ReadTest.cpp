// AGS 4 files: synthetic ones with the quirks of real files, and the real East India Dock
// file checked against the flattened CSVs of the same data (both readers must agree).

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <set>

namespace strata::io {
namespace {

using test::errorOf;
using test::hole;
using test::kTolM;

/// A small AGS 4 file: LOCA, GEOL, ABBR, UNIT, HORN groups in an order real files use.
const std::string kSite =
    "\"GROUP\",\"PROJ\"\r\n"
    "\"HEADING\",\"PROJ_ID\",\"PROJ_NAME\"\r\n"
    "\"UNIT\",\"\",\"\"\r\n"
    "\"TYPE\",\"ID\",\"X\"\r\n"
    "\"DATA\",\"P1\",\"Quay wall, phase 2\"\r\n"
    "\r\n"
    "\"GROUP\",\"ABBR\"\r\n"
    "\"HEADING\",\"ABBR_HDNG\",\"ABBR_CODE\",\"ABBR_DESC\"\r\n"
    "\"UNIT\",\"\",\"\",\"\"\r\n"
    "\"TYPE\",\"X\",\"X\",\"X\"\r\n"
    "\"DATA\",\"GEOL_LEG\",\"102\",\"MADE GROUND\"\r\n"
    "\"DATA\",\"GEOL_LEG\",\"202\",\"Silty CLAY\"\r\n"
    "\"DATA\",\"GEOL_GEOL\",\"LC\",\"London Clay Formation\"\r\n"
    "\r\n"
    "\"GROUP\",\"GEOL\"\r\n"
    "\"HEADING\",\"LOCA_ID\",\"GEOL_TOP\",\"GEOL_BASE\",\"GEOL_DESC\",\"GEOL_LEG\",\"GEOL_"
    "GEOL\"\r\n"
    "\"UNIT\",\"\",\"m\",\"m\",\"\",\"\",\"\"\r\n"
    "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"X\",\"PA\",\"PA\"\r\n"
    "\"DATA\",\"BH1\",\"1.00\",\"4.50\",\"Firm brown \"\"silty\"\" CLAY, "
    "fissured\",\"202\",\"LC\"\r\n"
    "\"DATA\",\"BH1\",\"0.00\",\"1.00\",\"MADE GROUND: brick, ash\",\"102\",\"\"\r\n"
    "\"DATA\",\"BH1\",\"4.50\",\"4.50\",\"Claystone band\",\"202\",\"LC\"\r\n"
    "\"DATA\",\"BH1\",\"4.50\",\"9.00\",\"No recovery\",\"\",\"\"\r\n"
    "\"DATA\",\"BH2\",\"0.00\",\"2.00\",\"Fill\",\"999\",\"\"\r\n"
    "\r\n"
    "\"GROUP\",\"LOCA\"\r\n"
    "\"HEADING\",\"LOCA_ID\",\"LOCA_NATE\",\"LOCA_NATN\",\"LOCA_GL\",\"LOCA_FDEP\"\r\n"
    "\"UNIT\",\"\",\"m\",\"m\",\"m\",\"m\"\r\n"
    "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"2DP\",\"2DP\"\r\n"
    "\"DATA\",\"BH1\",\"538590.00\",\"181020.00\",\"-0.75\",\"9.00\"\r\n"
    "\"DATA\",\"BH2\",\"538590.00\",\"181020.00\",\"5.10\",\"2.00\"\r\n"
    "\"DATA\",\"CPT9\",\"\",\"\",\"\",\"\"\r\n"
    "\r\n"
    "\"GROUP\",\"HORN\"\r\n"
    "\"HEADING\",\"LOCA_ID\",\"HORN_TOP\",\"HORN_BASE\",\"HORN_ORNT\",\"HORN_INCL\"\r\n"
    "\"UNIT\",\"\",\"m\",\"m\",\"deg\",\"deg\"\r\n"
    "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"0DP\",\"0DP\"\r\n"
    "\"DATA\",\"BH1\",\"0.00\",\"9.00\",\"0\",\"90\"\r\n";

field::BoreholeSet readText(const test::TempDir& dir, const std::string& text,
                            const BoreholeReadOptions& o = {}) {
    auto path = dir / "site.ags";
    test::writeFile(path, text);
    return readBoreholes(path, o);
}

TEST(Ags4Read, SortsKeepsZeroThicknessAndNamesUnits) {
    test::TempDir dir("ags4_site");
    auto set = readText(dir, kSite);
    EXPECT_EQ(set.srs, "EPSG:27700");
    ASSERT_EQ(set.holes.size(), 2u); // CPT9 has no position and no strata: skipped
    const auto& bh1 = hole(set, "BH1");
    EXPECT_DOUBLE_EQ(bh1.collarZ, -0.75);
    ASSERT_EQ(bh1.intervals.size(), 4u);
    EXPECT_EQ(bh1.intervals[0].unit, "102"); // sorted top down, GEOL_GEOL empty: legend
    EXPECT_EQ(bh1.intervals[1].unit, "LC");  // GEOL_GEOL wins when filled
    EXPECT_NEAR(bh1.intervals[2].topDepthM, 4.5, kTolM);
    EXPECT_NEAR(bh1.intervals[2].baseDepthM, 4.5, kTolM); // zero thickness kept
    EXPECT_EQ(bh1.intervals[3].unit, "");                 // empty codes: unknown
    EXPECT_EQ(set.units.at("LC").name, "London Clay Formation");
    EXPECT_EQ(set.units.at("102").name, "MADE GROUND");
    EXPECT_EQ(set.units.at("999").name, "999"); // not in ABBR: named by its code
    // Two holes at the same position are the builder's business, not an error.
    EXPECT_EQ(hole(set, "BH2").x, bh1.x);
}

TEST(Ags4Read, StratigraphyOnlyLeavesRowsWithoutGeologyUnknown) {
    test::TempDir dir("ags4_geol_only");
    BoreholeReadOptions o;
    o.agsUnit = AgsUnitSource::Stratigraphy;
    auto set = readText(dir, kSite, o);
    const auto& bh1 = hole(set, "BH1");
    EXPECT_EQ(bh1.intervals[0].unit, "");
    EXPECT_EQ(bh1.intervals[1].unit, "LC");
    EXPECT_EQ(set.units.size(), 1u);
}

TEST(Ags4Read, LegendCsvNamesOverrideAbbr) {
    test::TempDir dir("ags4_legend");
    auto legend = dir / "legend.csv";
    test::writeFile(legend, "code,name,r,g,b\n999,Fill (unclassified),10,20,30\n");
    BoreholeReadOptions o;
    o.legendCsvs = {legend};
    auto set = readText(dir, kSite, o);
    EXPECT_EQ(set.units.at("999").name, "Fill (unclassified)");
    EXPECT_EQ(set.units.at("999").colour, (Rgb{10, 20, 30}));
    EXPECT_EQ(set.units.at("102").name, "MADE GROUND");
}

TEST(Ags4Read, ErrorsNameFileLineHoleAndDepths) {
    test::TempDir dir("ags4_errors");
    const std::string file = (dir / "site.ags").string();
    auto replaced = [](std::string s, const std::string& from, const std::string& to) {
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {replaced(kSite, "\"UNIT\",\"\",\"m\",\"m\",\"\"", "\"UNIT\",\"\",\"m\",\"cm\",\"\""),
         ":17: unit 'cm' of GEOL_BASE is not a length unit Strata reads (m or ft)"},
        {replaced(kSite, "\"DATA\",\"BH2\",\"538590.00\"", "\"DATA\",\"BH1\",\"538590.00\""),
         ":30: borehole 'BH1' is already defined at " + file + ":29"},
        {replaced(kSite, "\"TYPE\",\"ID\",\"X\"", "\"KIND\",\"ID\",\"X\""),
         ":4: unknown AGS 4 data descriptor 'KIND'"},
        {replaced(kSite, "\"DATA\",\"P1\",\"Quay wall, phase 2\"", "\"DATA\",\"P1\",\"Quay"),
         // The open quote runs on into the next lines: one record with a third field.
         ":5: row has 3 fields but group PROJ has 2 headings"},
        {replaced(kSite, "\"GROUP\",\"LOCA\"", "\"GROUP\",\"SITE\""),
         ": no LOCA group, so the file places no borehole"},
    };
    for (const auto& c : cases) {
        auto m = errorOf<ParseError>([&] { readText(dir, c.text); });
        EXPECT_NE(m.find(file + c.expect), std::string::npos) << m;
    }
}

TEST(Ags4Read, DetectsFormats) {
    test::TempDir dir("ags4_detect");
    auto p = dir / "f";
    test::writeFile(p, "\xEF\xBB\xBF\r\n\"GROUP\",\"PROJ\"\r\n");
    EXPECT_EQ(detectBoreholeFormat(p), BoreholeFormat::Ags4);
    test::writeFile(p, "GROUP,PROJ\n");
    EXPECT_EQ(detectBoreholeFormat(p), BoreholeFormat::Ags4);
    test::writeFile(p, "\"**PROJ\"\n");
    EXPECT_EQ(detectBoreholeFormat(p), BoreholeFormat::Ags3);
    test::writeFile(p, "id,x,y,z\n");
    EXPECT_EQ(detectBoreholeFormat(p), BoreholeFormat::Csv);
    test::writeFile(p, "");
    EXPECT_EQ(detectBoreholeFormat(p), BoreholeFormat::Csv);
    EXPECT_THROW(detectBoreholeFormat(dir / "missing.ags"), IoError);
    EXPECT_THROW(detectBoreholeFormat(dir.path()), IoError);
}

} // namespace
} // namespace strata::io
