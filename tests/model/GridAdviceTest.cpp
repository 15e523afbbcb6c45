// A grid far larger than its boreholes justify is warned about, with a cell size to use.

#include "strata/model/LayerCake.hpp"

#include <gtest/gtest.h>

namespace strata::model {
namespace {

field::BoreholeSet spread(int holes, double widthM, double heightM) {
    field::BoreholeSet set;
    for (int k = 0; k < holes; ++k) {
        field::Borehole h;
        h.id = "H" + std::to_string(k);
        h.x = widthM * k / (holes - 1);
        h.y = heightM * ((k * 5) % holes) / (holes - 1);
        h.intervals.push_back({0.0, 5.0, "A", ""});
        set.holes.push_back(h);
    }
    return set;
}

TEST(GridAdvice, TwentyOneHolesOverSeventeenByFortyFourKilometresAtTenMetres) {
    // The case of a real AGS file: 7.6 M cells for 21 holes, built without a word.
    auto set = spread(21, 17000, 44000);
    auto grid = gridForBoreholes(set, 10.0, 10.0);
    EXPECT_GT(grid.cellCount(), 7'000'000u);
    auto advice = gridSizeAdvice(grid, set.holes.size());
    ASSERT_TRUE(advice);
    EXPECT_NE(advice->find("for 21 borehole(s)"), std::string::npos) << *advice;
    // 17 x 44 km / 250 000 cells = 55 m; the next 1-2-5 step is 100 m.
    EXPECT_NE(advice->find("consider --cell 100 (about 7"), std::string::npos) << *advice;
}

TEST(GridAdvice, ReasonableGridsAndOneCellGridsAreSilent) {
    auto set = spread(40, 8000, 6000);
    EXPECT_FALSE(gridSizeAdvice(gridForBoreholes(set, 100.0, 100.0), set.holes.size()));
    // Many holes justify a fine grid: 1.2 M cells for 200 holes is 6000 per hole.
    auto dense = spread(200, 1100, 1100);
    EXPECT_FALSE(gridSizeAdvice(gridForBoreholes(dense, 1.0, 0.0), dense.holes.size()));
    auto one = spread(2, 0, 0);
    auto g = gridForBoreholes(one, 10.0, 0.0);
    EXPECT_EQ(g.cellCount(), 1u);
    EXPECT_FALSE(gridSizeAdvice(g, 2));
    EXPECT_FALSE(gridSizeAdvice(g, 0));
}

} // namespace
} // namespace strata::model
