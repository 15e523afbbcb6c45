// The GPU upload view: packed materials (odd counts), rebased tile offsets, per-cell tops.

#include "strata/core/StackGridBuilder.hpp"
#include "strata/core/StackUpload.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

namespace strata {
namespace {

StackGrid threeByTwo() {
    MaterialTable m;
    for (int k = 1; k <= 5; ++k) m.add({"m" + std::to_string(k), std::to_string(k), {}});
    StackGridBuilder b(Grid2D{0, 0, 1, 1, 3, 2, ""}, -10.0, m);
    // 1, 2, 0, 3, 1, 4 intervals: 11 in all (odd).
    const std::vector<std::vector<MaterialId>> ids = {{5}, {1, 2}, {}, {3, 4, 5}, {2}, {1, 2, 3, 4}};
    for (const auto& s : ids) {
        std::vector<float> tops;
        for (std::size_t k = 0; k < s.size(); ++k) tops.push_back(float(k + 1) * 1.5f);
        b.appendStack(s, tops);
    }
    return b.finish();
}

TEST(StackUpload, PacksMaterialsTwoPerWordWithoutReadingPastAnOddEnd) {
    const auto g = threeByTwo();
    const auto up = makeStackUpload(g);
    ASSERT_EQ(up.tiles.size(), 1u);
    const auto& t = up.tiles[0];
    EXPECT_EQ(t.materialWords.size(), 6u); // 11 materials in 6 words
    for (std::uint64_t k = 0; k < g.intervalCount(); ++k)
        EXPECT_EQ(unpackMaterial(t.materialWords, k), g.materialIds()[k]) << k;
    EXPECT_EQ(t.materialWords.back() >> 16, 0u); // the padding half
    EXPECT_EQ(up.maxStackSize, 4u);
    EXPECT_FLOAT_EQ(up.maxTop, 6.0f);
    EXPECT_EQ(up.cellTop, (std::vector<float>{1.5f, 3.0f, 0.0f, 4.5f, 1.5f, 6.0f}));
}

TEST(StackUpload, TilesOfWholeRowsWithRebasedOffsets) {
    const auto g = threeByTwo();
    // Row 0 holds 3 intervals, row 1 holds 8: alone over a limit of 7.
    EXPECT_THROW(makeStackUpload(g, 7), ValueError);
    EXPECT_THROW(makeStackUpload(g, 0), ValueError);
    const auto two = makeStackUpload(g, 8);
    ASSERT_EQ(two.tiles.size(), 2u);
    EXPECT_EQ(two.tiles[1].firstRow, 1u);
    EXPECT_EQ(two.tiles[1].firstInterval, 3u);
    EXPECT_EQ(two.tiles[1].offsets, (std::vector<std::uint32_t>{0, 3, 4, 8}));
    EXPECT_EQ(unpackMaterial(two.tiles[1].materialWords, 0), 3);
    EXPECT_FLOAT_EQ(two.tiles[1].tops[0], 1.5f);
    EXPECT_EQ(two.tileOfRow(0), 0u);
    EXPECT_EQ(two.tileOfRow(1), 1u);
}

} // namespace
} // namespace strata
