#include "strata/core/Grid2D.hpp"
#include "strata/core/MaterialTable.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace strata;

TEST(Grid2DTest, cellsAreHalfOpenWithClosedLastColumnAndRow) {
    Grid2D g{10.0, 20.0, 2.0, 5.0, 3, 2, ""};
    EXPECT_EQ(g.cellAt(10.0, 20.0), (CellIndex{0, 0}));
    EXPECT_EQ(g.cellAt(12.0, 20.0), (CellIndex{1, 0})); // west edge belongs to the cell
    EXPECT_EQ(g.cellAt(16.0, 30.0), (CellIndex{2, 1})); // east/north edges: last cell closed
    EXPECT_FALSE(g.cellAt(16.0001, 25.0));
    EXPECT_FALSE(g.cellAt(9.9999, 25.0));
    EXPECT_FALSE(g.cellAt(11.0, 30.0001));
}

TEST(Grid2DTest, nanIsOutside) {
    Grid2D g{0, 0, 1, 1, 4, 4, ""};
    EXPECT_FALSE(g.cellAt(std::nan(""), 1.0));
    EXPECT_FALSE(g.cellAt(1.0, std::numeric_limits<double>::infinity()));
}

TEST(Grid2DTest, hugeOriginWithDecimetreCells) {
    Grid2D g{1e7, 1e7, 0.1, 0.1, 1000, 1000, ""};
    for (std::uint32_t i : {0u, 1u, 499u, 998u, 999u}) {
        auto c = g.cellAt(g.centreX(i), g.centreY(999 - i));
        ASSERT_TRUE(c);
        EXPECT_EQ(c->i, i);
        EXPECT_EQ(c->j, 999 - i);
    }
}

TEST(Grid2DTest, validateNamesTheProblem) {
    Grid2D g{0, 0, 0.0, 1, 1, 1, ""};
    try {
        g.validate();
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("dx"), std::string::npos);
    }
    EXPECT_THROW((Grid2D{0, 0, 1, 1, 0, 5, ""}.validate()), ValueError);
    EXPECT_THROW((Grid2D{std::nan(""), 0, 1, 1, 1, 1, ""}.validate()), ValueError);
}

TEST(MaterialTableTest, idZeroIsUnknown) {
    MaterialTable t;
    EXPECT_EQ(t.size(), 1u);
    EXPECT_EQ(t.at(kUnknownMaterial).name, "unknown");
    auto id = t.add({"clay", "2", Rgb{0, 146, 0}});
    EXPECT_EQ(id, 1);
    EXPECT_EQ(t.findByCode("2"), MaterialId(1));
    EXPECT_FALSE(t.findByCode("3"));
    EXPECT_THROW(t.at(2), ValueError);
}

TEST(MaterialTableTest, refusesMoreThan65535Materials) {
    MaterialTable t;
    for (int k = 1; k <= 65535; ++k) t.add({"m", std::to_string(k), std::nullopt});
    EXPECT_EQ(t.size(), 65536u);
    EXPECT_THROW(t.add({"one too many", "x", std::nullopt}), ValueError);
}

// Numbers in messages are written exactly (shortestDecimal), never as std::to_string's
// six decimals: a width of -1e-9 read "-0.000000", which hides what is wrong.
TEST(Grid2DTest, badCellSizeIsPrintedExactly) {
    auto message = [](const Grid2D& g) {
        try {
            g.validate();
        } catch (const ValueError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(Grid2D{0, 0, -1e-9, 1, 2, 2, ""}), "grid: cell width dx = -1e-09 is not > 0");
    EXPECT_EQ(message(Grid2D{0, 0, 1, -2.5e-7, 2, 2, ""}),
              "grid: cell height dy = -2.5e-07 is not > 0");
    EXPECT_EQ(message(Grid2D{std::nan(""), 0.125, 1, 1, 2, 2, ""}),
              "grid: origin (nan, 0.125) is not finite");
}
