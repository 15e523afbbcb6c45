// Operators take fields in canonical form, but a grid assembled from arrays need not be: a
// zero-thickness interval, a repeated material, cell flags. Every result must still be
// canonical, hold the same field, and keep hair-thin intervals.

#include "algebra/AlgebraOracle.hpp"
#include "strata/algebra/ObjectOps.hpp"
#include "strata/algebra/Overlay.hpp"
#include "strata/algebra/PropertyOps.hpp"
#include "strata/algebra/Reclass.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

// Cell 0: clay (0,1], clay (1,2] (unmerged), sand (2,2] (zero thickness), sand (2,3];
// cell 1: clay (0,0.01], peat (0.01,0.0100001] (1e-7 m), clay (0.0100001,1].
StackGrid rawGrid() {
    Grid2D g{0, 0, 1, 1, 2, 1, ""};
    OffsetArray offsets(3, OffsetWidth::Narrow32);
    offsets.set(1, 4);
    offsets.set(2, 7);
    StackGrid grid(g, 0.0, namedTable({"clay", "sand", "peat"}), offsets, {1, 1, 2, 2, 1, 3, 1},
                   {1.0f, 2.0f, 2.0f, 3.0f, 0.01f, 0.0100001f, 1.0f});
    grid.setCellFlags({kCellFlagBorehole, 0});
    return grid;
}

} // namespace

TEST(NonCanonicalInputTest, resultsAreCanonicalAndKeepHairThinIntervals) {
    const auto raw = rawGrid();
    ASSERT_FALSE(raw.isCanonical());
    const auto r = reclass(raw, {{"sand", "gravel"}});
    EXPECT_TRUE(r.isCanonical());
    ASSERT_EQ(r.intervalCount(), 5u);
    EXPECT_EQ(r.stack(0).size(), 2u);
    EXPECT_EQ(r.stack(0).top[0], 2.0f);
    EXPECT_EQ(r.stack(1).top[1], 0.0100001f); // the 1e-7 m peat survives
    EXPECT_EQ(std::vector<std::uint8_t>(r.cellFlags().begin(), r.cellFlags().end()),
              (std::vector<std::uint8_t>{kCellFlagBorehole, 0}));

    const auto e = extractMaterial(raw, "peat");
    EXPECT_TRUE(e.isCanonical());
    ASSERT_EQ(e.intervalCount(), 2u);
    EXPECT_EQ(e.tops()[1] - e.tops()[0], 0.0100001f - 0.01f);

    const auto c = removeMaterial(raw, "peat", {.collapse = true});
    EXPECT_TRUE(c.isCanonical());
    ASSERT_EQ(c.stack(1).size(), 1u);

    const auto bodies = labelGeobodies(raw);
    EXPECT_TRUE(bodies.grid.isCanonical());
    // clay of both cells overlaps in (0, 1]: one body of 3 intervals; sand; peat.
    ASSERT_EQ(bodies.bodies.size(), 3u);
    EXPECT_EQ(bodies.bodies[0].intervals, 3u);
    EXPECT_DOUBLE_EQ(bodies.bodies[0].volumeM3, 2.0 + (0.01f + (1.0 - 0.0100001f)));
    EXPECT_EQ(bodies.bodies[2].intervals, 1u);

    std::vector<const StackGrid*> inputs{&raw, &raw};
    const auto o =
        overlay(inputs, raw.materials(), [](const OverlayPiece& p) { return p.material[1]; });
    EXPECT_TRUE(o.isCanonical());
    EXPECT_EQ(fieldDifference(o, reclass(raw, {})), "");
    EXPECT_TRUE(o.cellFlags().empty());
}

TEST(NonCanonicalInputTest, topsThatFallOrAreNotFiniteAreNamedNotRelabelled) {
    // The relabelling operators write runs straight into the result; a top below the one
    // under it, or not finite, leaves that to the builder, whose error names the cell.
    Grid2D g{0, 0, 1, 1, 2, 1, ""};
    for (float bad : {0.5f, std::numeric_limits<float>::infinity(),
                      std::numeric_limits<float>::quiet_NaN()}) {
        OffsetArray offsets(3, OffsetWidth::Narrow32);
        offsets.set(1, 1);
        offsets.set(2, 3);
        const StackGrid grid(g, 0.0, namedTable({"clay", "sand"}), offsets, {1, 1, 2},
                             {1.0f, 2.0f, bad});
        try {
            (void)removeMaterial(grid, "clay");
            ADD_FAILURE() << "top " << bad << " was relabelled";
        } catch (const ValueError& e) {
            EXPECT_NE(std::string(e.what()).find("cell (1, 0)"), std::string::npos) << e.what();
        }
        EXPECT_THROW((void)reclass(grid, {{"sand", "x"}}), ValueError) << bad;
    }
}
