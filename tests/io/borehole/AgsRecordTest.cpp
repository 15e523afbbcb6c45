// AGS 4 and AGS 3 rows whose quoted description holds a line break are one row (RFC 4180
// records): the row keeps its first line for messages, the rows after it their own lines.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

using test::errorOf;
using test::hole;

const std::string kAgs4 = "\"GROUP\",\"LOCA\"\r\n"
                          "\"HEADING\",\"LOCA_ID\",\"LOCA_NATE\",\"LOCA_NATN\",\"LOCA_GL\"\r\n"
                          "\"UNIT\",\"\",\"m\",\"m\",\"m\"\r\n"
                          "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"2DP\"\r\n"
                          "\"DATA\",\"BH1\",\"100.00\",\"200.00\",\"5.00\"\r\n"
                          "\r\n"
                          "\"GROUP\",\"GEOL\"\r\n"
                          "\"HEADING\",\"LOCA_ID\",\"GEOL_TOP\",\"GEOL_BASE\",\"GEOL_DESC\","
                          "\"GEOL_LEG\"\r\n"
                          "\"UNIT\",\"\",\"m\",\"m\",\"\",\"\"\r\n"
                          "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"X\",\"PA\"\r\n"
                          "\"DATA\",\"BH1\",\"0.00\",\"1.00\",\"Soft CLAY,\r\n"
                          "becoming firm\",\"202\"\r\n"
                          "\"DATA\",\"BH1\",\"1.00\",\"3.00\",\"SAND\",\"430\"\r\n";

const std::string kAgs3 =
    "\"**HOLE\"\r\n"
    "\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\",\"*HOLE_GL\"\r\n"
    "\"<UNITS>\",\"m\",\"m\",\"m\"\r\n"
    "\"BH1\",\"100.00\",\"200.00\",\"5.00\"\r\n"
    "\r\n"
    "\"**GEOL\"\r\n"
    "\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\",\"*GEOL_DESC\",\"*GEOL_LEG\"\r\n"
    "\"<UNITS>\",\"m\",\"m\",\"\",\"\"\r\n"
    "\"BH1\",\"0.00\",\"1.00\",\"Soft CLAY,\nbecoming firm\",\"202\"\r\n"
    "\"BH1\",\"1.00\",\"3.00\",\"SAND\",\"430\"\r\n";

TEST(AgsRecord, Ags4RowWithALineBreakInQuotesIsOneRow) {
    test::TempDir dir("ags4_multiline");
    auto path = dir / "site.ags";
    test::writeFile(path, kAgs4);
    auto set = readBoreholes(path);
    const auto& bh = hole(set, "BH1");
    ASSERT_EQ(bh.intervals.size(), 2u);
    EXPECT_EQ(bh.intervals[0].unit, "202");
    EXPECT_EQ(bh.intervals[0].source, path.string() + ":11"); // its first line
    EXPECT_EQ(bh.intervals[1].source, path.string() + ":13");
}

TEST(AgsRecord, Ags3RowWithALineBreakInQuotesIsOneRow) {
    test::TempDir dir("ags3_multiline");
    auto path = dir / "site.ags";
    test::writeFile(path, kAgs3);
    auto set = readBoreholes(path);
    const auto& bh = hole(set, "BH1");
    ASSERT_EQ(bh.intervals.size(), 2u);
    EXPECT_EQ(bh.intervals[0].unit, "202");
    EXPECT_EQ(bh.intervals[0].source, path.string() + ":9");
    EXPECT_EQ(bh.intervals[1].source, path.string() + ":11");
}

TEST(AgsRecord, UnclosedQuoteIsReportedAtTheQuote) {
    test::TempDir dir("ags_unclosed");
    auto path = dir / "site.ags";
    test::writeFile(path, kAgs4 + "\"DATA\",\"BH1\",\"3.00\",\"4.00\",\"never closed,9\r\n");
    auto m = errorOf<ParseError>([&] { readBoreholes(path); });
    EXPECT_EQ(m, path.string() + ":14:28: the quoted field opened here is never closed (no "
                                 "closing double quote before the end of the file)");
}

} // namespace
} // namespace strata::io
