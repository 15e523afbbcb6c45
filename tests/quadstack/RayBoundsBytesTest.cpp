// The ray bounds' byte count computed from the tree alone (what `strata info` reports without
// building them) against the bounds built, and their highest top against QuadStack::maxTop.

#include "strata/quadstack/RayBounds.hpp"

#include "algebra/RandomStacks.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace strata::quadstack {
namespace {

/// The QuadStacks to compare on: layered models with lenses (deep trees, *-intervals,
/// routing nodes), random stacks of every shape (rows, columns, single cells), one gstack.
std::vector<std::pair<std::string, QuadStack>> models() {
    std::vector<std::pair<std::string, QuadStack>> out;
    for (std::uint64_t seed : {3u, 11u}) {
        test::LayeredSpec spec;
        spec.nx = 37, spec.ny = 23, spec.nz = 60, spec.layers = 8, spec.lenses = 5;
        spec.seed = seed;
        out.emplace_back("layered seed " + std::to_string(seed),
                         buildQuadStack(buildStacks(test::makeLayeredVolume(spec))));
    }
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 37u}, std::pair{37u, 1u},
                          std::pair{13u, 7u}, std::pair{16u, 16u}}) {
        for (std::uint32_t materials : {1u, 3u}) {
            test::RandomStacksSpec r;
            r.nx = nx, r.ny = ny, r.materials = materials, r.maxIntervals = 7;
            r.seed = nx * 100 + ny + materials;
            out.emplace_back("random " + std::to_string(nx) + " x " + std::to_string(ny) + ", " +
                                 std::to_string(materials) + " materials",
                             buildQuadStack(test::randomStacks(r)));
        }
    }
    StackBuildSpec one;
    one.grid = {0, 0, 10, 10, 9, 6, ""};
    one.materials.add({"sand", "1", std::nullopt});
    out.emplace_back("one gstack", buildQuadStack(buildStackGrid(
                                       one, [](std::uint64_t c, StackSink& s) {
                                           s.push(1, 1.0f + float(c % 5) * 0.25f);
                                       })));
    return out;
}

TEST(RayBoundsBytes, EqualsTheBytesOfTheBoundsBuilt) {
    for (const auto& [name, qs] : models()) {
        ASSERT_NO_THROW(qs.validate()) << name;
        const RayBounds b = computeRayBounds(qs);
        EXPECT_EQ(rayBoundsBytes(qs), b.bytes()) << name;
        bool stars = false;
        for (auto m : qs.entryMaterials()) stars |= m == kStar;
        if (name.starts_with("layered")) {
            EXPECT_TRUE(stars) << name << ": no *-intervals to count";
        }
    }
}

TEST(RayBoundsBytes, TheRootsHighestTopIsTheQuadStacksMaxTop) {
    // What lets the renderer take the scene's top from the bounds instead of decoding the
    // heightfield pool again.
    for (const auto& [name, qs] : models()) {
        const RayBounds b = computeRayBounds(qs);
        ASSERT_FALSE(b.nodeTop.empty()) << name;
        EXPECT_EQ(b.nodeTop[0], qs.maxTop()) << name;
    }
}

} // namespace
} // namespace strata::quadstack
