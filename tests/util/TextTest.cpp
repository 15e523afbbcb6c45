// The shared text helpers: ASCII-only lower-casing (UTF-8 bytes pass through) and the
// shortest round-trip decimal form, the same in every locale.
#include "strata/util/Text.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <clocale>
#include <cmath>
#include <limits>

using namespace strata;

TEST(TextTest, asciiLowerTouchesOnlyAsciiLetters) {
    EXPECT_EQ(asciiLower("NCOLS Cellsize XLLCENTER"), "ncols cellsize xllcenter");
    EXPECT_EQ(asciiLower("Zand-FIJN_2 (Ü)"), "zand-fijn_2 (Ü)"); // the UTF-8 bytes of Ü stay
    EXPECT_EQ(asciiLower(""), "");
    EXPECT_EQ(asciiLower(std::string_view("A\0B", 3)), std::string("a\0b", 3));
}

TEST(TextTest, shortestDecimalReadsBackExactly) {
    for (double v :
         {0.0, -0.0, 0.1, 538590.0, 10000000.25, 1e-300, 1e20, -2.5e-7, 6378137.0, 298.257223563,
          std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()}) {
        auto s = shortestDecimal(v);
        double back = 0.0;
        auto r = std::from_chars(s.data(), s.data() + s.size(), back);
        ASSERT_EQ(r.ec, std::errc()) << s;
        EXPECT_EQ(back, v) << s;
        EXPECT_EQ(std::signbit(back), std::signbit(v)) << s;
    }
    EXPECT_EQ(shortestDecimal(538590.0), "538590");
    EXPECT_EQ(shortestDecimal(0.1), "0.1");
    EXPECT_EQ(shortestDecimal(std::nan("")), "nan");
    EXPECT_EQ(shortestDecimal(-INFINITY), "-inf");
    // A decimal-comma locale changes nothing (if the machine has one).
    if (std::setlocale(LC_ALL, "de_DE.UTF-8")) {
        EXPECT_EQ(shortestDecimal(2.5), "2.5");
        std::setlocale(LC_ALL, "C");
    }
}

TEST(TextTest, editDistanceCountsEdits) {
    EXPECT_EQ(strata::editDistance("", ""), 0u);
    EXPECT_EQ(strata::editDistance("klei", "klei"), 0u);
    EXPECT_EQ(strata::editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(strata::editDistance("", "abc"), 3u);
}

TEST(TextTest, closestMatchSuggestsOnlyNearNames) {
    std::vector<std::string> names{"reclass", "overlay", "remove", "Zand fijn"};
    EXPECT_EQ(strata::closestMatch("reclas", names), "reclass");
    EXPECT_EQ(strata::closestMatch("zand fijn", names), "Zand fijn");
    EXPECT_EQ(strata::closestMatch("granite", names), std::nullopt);
    EXPECT_EQ(strata::closestMatch("x", {}), std::nullopt);
}

TEST(TextTest, shortestDecimalWritesMapCoordinatesInFixedNotation) {
    EXPECT_EQ(strata::shortestDecimal(100000.0), "100000");
    EXPECT_EQ(strata::shortestDecimal(-2000000.0), "-2000000");
    EXPECT_EQ(strata::shortestDecimal(100000.0f), "100000");
    EXPECT_EQ(strata::shortestDecimal(0.0001), "0.0001");
    EXPECT_EQ(strata::shortestDecimal(1e20), "1e+20");
    EXPECT_EQ(strata::shortestDecimal(1e-7), "1e-07");
}
