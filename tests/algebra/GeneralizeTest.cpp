#include "strata/algebra/Generalize.hpp"

#include "RandomStacks.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace strata;
using namespace strata::algebra;
using strata::test::randomStacks;
using strata::test::RandomStacksSpec;

namespace {

constexpr std::int64_t kNodata = 0; // voxel label of unknown; materials are coded by id
constexpr double kRelTol = 1e-9;    // relative tolerance of volume sums (double rounding)

VoxelSpec voxelSpec(double dzM, std::uint32_t nz) {
    VoxelSpec v;
    v.dz = dzM;
    v.nz = nz;
    v.type = VoxelType::UInt16;
    v.nodata = kNodata;
    return v;
}

/// The majority label of a block, voxel by voxel: unknown counts, ties to the smallest known.
VoxelVolume naiveLod(const VoxelVolume& in, std::uint32_t fx, std::uint32_t fy) {
    auto geom = in.geometry;
    geom.grid.dx *= fx;
    geom.grid.dy *= fy;
    geom.grid.nx = (in.geometry.grid.nx + fx - 1) / fx;
    geom.grid.ny = (in.geometry.grid.ny + fy - 1) / fy;
    auto out = VoxelVolume::allocate(geom, in.type, in.order);
    out.nodata = in.nodata;
    out.legend = in.legend;
    for (std::uint32_t J = 0; J < geom.grid.ny; ++J)
        for (std::uint32_t I = 0; I < geom.grid.nx; ++I)
            for (std::uint32_t z = 0; z < geom.nz; ++z) {
                std::map<std::int64_t, int> count;
                for (std::uint32_t j = J * fy; j < std::min(in.geometry.grid.ny, (J + 1) * fy); ++j)
                    for (std::uint32_t i = I * fx; i < std::min(in.geometry.grid.nx, (I + 1) * fx);
                         ++i)
                        ++count[in.label(i, j, z)];
                std::int64_t best = kNodata;
                int bestCount = 0;
                for (auto [label, c] : count) // increasing label: the first of a tie wins
                    if (c > bestCount || (c == bestCount && best == kNodata)) {
                        best = label;
                        bestCount = c;
                    }
                out.setLabel(I, J, z, best);
            }
    return out;
}

/// Voxels (i, j, z) where the input and the generalised volume differ, times the voxel volume.
double naiveMisclassified(const VoxelVolume& in, const VoxelVolume& out, std::uint32_t fx,
                          std::uint32_t fy) {
    std::uint64_t n = 0;
    const auto& g = in.geometry;
    for (std::uint32_t j = 0; j < g.grid.ny; ++j)
        for (std::uint32_t i = 0; i < g.grid.nx; ++i)
            for (std::uint32_t z = 0; z < g.nz; ++z)
                n += in.label(i, j, z) != out.label(i / fx, j / fy, z);
    return double(n) * g.grid.dx * g.grid.dy * g.dz;
}

double naiveKnown(const VoxelVolume& in) {
    std::uint64_t n = 0;
    const auto& g = in.geometry;
    for (std::uint32_t j = 0; j < g.grid.ny; ++j)
        for (std::uint32_t i = 0; i < g.grid.nx; ++i)
            for (std::uint32_t z = 0; z < g.nz; ++z)
                n += in.label(i, j, z) != kNodata;
    return double(n) * g.grid.dx * g.grid.dy * g.dz;
}

/// Property of the interval holding voxel z's centre in cell c, or NaN above the stack.
double valueAt(const StackGrid& g, std::uint64_t c, std::uint32_t z, double dzM) {
    const auto s = g.stack(c);
    const auto k = s.intervalAt((z + 0.5) * dzM);
    if (k == s.size())
        return NAN;
    return g.properties()[0].values[g.offsets()[c] + k];
}

/// Checks every known output interval's property against the thickness-weighted mean of the
/// input voxels of its material, run by run of equal output material.
void expectThicknessMeans(const StackGrid& in, const StackGrid& out, std::uint32_t fx,
                          std::uint32_t fy, double dzM, std::uint32_t nz) {
    const auto vin = toVoxels(in, voxelSpec(dzM, nz));
    const auto vout = toVoxels(out, voxelSpec(dzM, nz));
    const auto& g = in.grid();
    for (std::uint32_t J = 0; J < out.grid().ny; ++J)
        for (std::uint32_t I = 0; I < out.grid().nx; ++I) {
            const auto oc = out.grid().cellNumber({I, J});
            std::uint32_t z = 0;
            while (z < nz) {
                const auto label = vout.label(I, J, z);
                std::uint32_t end = z;
                double sum = 0.0, weight = 0.0;
                for (; end < nz && vout.label(I, J, end) == label; ++end)
                    for (std::uint32_t j = J * fy; j < std::min(g.ny, (J + 1) * fy); ++j)
                        for (std::uint32_t i = I * fx; i < std::min(g.nx, (I + 1) * fx); ++i)
                            if (vin.label(i, j, end) == label) {
                                sum += valueAt(in, g.cellNumber({i, j}), end, dzM);
                                weight += 1.0;
                            }
                if (label != kNodata) {
                    for (auto k = z; k < end; ++k) {
                        ASSERT_NEAR(valueAt(out, oc, k, dzM), sum / weight,
                                    1e-5 * std::max(1.0, sum / weight))
                            << "output cell (" << I << ", " << J << ") voxel " << k;
                    }
                }
                z = end;
            }
        }
}

/// Generalises, and compares materials, misclassified and known volume with the voxel oracle.
LodResult expectMatchesVoxelOracle(const StackGrid& in, std::uint32_t fx, std::uint32_t fy,
                                   double dzM) {
    const auto nz = std::uint32_t(std::ceil(in.maxTop() / dzM)) + 1;
    auto r = generalize(in, {fx, fy, 0});
    EXPECT_TRUE(r.grid.isCanonical());
    EXPECT_NO_THROW(r.grid.validate());
    const auto vin = toVoxels(in, voxelSpec(dzM, nz));
    const auto expected = naiveLod(vin, fx, fy);
    const auto got = toVoxels(r.grid, voxelSpec(dzM, nz));
    EXPECT_EQ(got.geometry.grid, expected.geometry.grid);
    EXPECT_EQ(got.data, expected.data) << fx << " x " << fy;
    // The oracle's stacks are the canonical stacks of its voxels: same intervals, same tops.
    auto oracle = buildStacks(expected);
    EXPECT_EQ(oracle.intervalCount(), r.grid.intervalCount());
    const double mis = naiveMisclassified(vin, expected, fx, fy);
    EXPECT_NEAR(r.misclassifiedVolumeM3, mis, kRelTol * std::max(1.0, mis));
    const double known = naiveKnown(vin);
    EXPECT_NEAR(r.knownVolumeM3, known, kRelTol * std::max(1.0, known));
    return r;
}

} // namespace

TEST(GeneralizeTest, majorityMatchesVoxelOracleOnRandomGrids2x2And3x3) {
    for (std::uint64_t seed = 1; seed <= 60; ++seed)
        for (std::uint32_t f : {2u, 3u}) {
            RandomStacksSpec r;
            r.nx = 1 + std::uint32_t(seed % 7);
            r.ny = 1 + std::uint32_t((seed / 7) % 7);
            r.materials = 1 + std::uint32_t(seed % 4);
            r.seed = seed;
            SCOPED_TRACE("seed " + std::to_string(seed) + " factor " + std::to_string(f));
            expectMatchesVoxelOracle(randomStacks(r), f, f, r.dzM);
        }
}

TEST(GeneralizeTest, unequalFactorsMatchVoxelOracle) {
    RandomStacksSpec r;
    r.nx = 7;
    r.ny = 5;
    r.seed = 99;
    const auto in = randomStacks(r);
    expectMatchesVoxelOracle(in, 3, 2, r.dzM);
    expectMatchesVoxelOracle(in, 1, 4, r.dzM);
}

TEST(GeneralizeTest, thicknessRuleAveragesPropertiesOverTheOutputIntervalsPieces) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        RandomStacksSpec r;
        r.nx = 5;
        r.ny = 4;
        r.properties = true;
        r.seed = seed;
        const auto in = randomStacks(r);
        const auto nz = std::uint32_t(std::ceil(in.maxTop() / r.dzM)) + 1;
        for (std::uint32_t f : {2u, 3u}) {
            SCOPED_TRACE("seed " + std::to_string(seed) + " factor " + std::to_string(f));
            auto out = expectMatchesVoxelOracle(in, f, f, r.dzM);
            ASSERT_EQ(out.grid.properties().size(), 1u);
            EXPECT_EQ(out.grid.properties()[0].name, "density");
            EXPECT_EQ(out.grid.properties()[0].unit, "kg/m3");
            expectThicknessMeans(in, out.grid, f, f, r.dzM, nz);
        }
    }
}

TEST(GeneralizeTest, syntheticLayeredModelMatchesVoxelOracle) {
    test::LayeredSpec spec;
    spec.nx = 13;
    spec.ny = 11;
    spec.nz = 30;
    spec.nodata = 255; // air above the ground: unknown
    auto in = buildStacks(test::makeLayeredVolume(spec));
    for (std::uint32_t f : {2u, 3u, 4u}) {
        // Materials of buildStacks are coded by label; recode by id for the id-label oracle.
        auto table = in.materials();
        for (std::size_t id = 1; id < table.size(); ++id) {
            auto m = table.at(MaterialId(id));
            m.code = std::to_string(id);
            table.set(MaterialId(id), m);
        }
        auto recoded = in;
        recoded.setMaterials(table);
        auto r = expectMatchesVoxelOracle(recoded, f, f, spec.dz);
        EXPECT_GT(r.misclassifiedVolumeM3, 0.0); // folded layers do not survive coarsening
        EXPECT_LT(r.misclassifiedShare(), 0.5);
        ASSERT_TRUE(r.grid.voxelSource());
        EXPECT_EQ(*r.grid.voxelSource(), *in.voxelSource());
    }
}

TEST(GeneralizeTest, factorOneIsTheIdentity) {
    RandomStacksSpec r;
    r.properties = true;
    r.flags = true;
    const auto in = randomStacks(r);
    auto out = generalize(in, {1, 1, 0});
    EXPECT_EQ(out.grid, in);
    EXPECT_EQ(out.misclassifiedVolumeM3, 0.0);
    EXPECT_GT(out.knownVolumeM3, 0.0);
}

TEST(GeneralizeTest, zeroFactorIsRefused) {
    const auto in = randomStacks({});
    EXPECT_THROW(generalize(in, {0, 2, 0}), ValueError);
    EXPECT_THROW(generalize(in, {2, 0, 0}), ValueError);
}

TEST(GeneralizeTest, oneCellAndOneRowGrids) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        RandomStacksSpec r;
        r.seed = seed;
        r.nx = 1;
        r.ny = 1;
        auto one = randomStacks(r);
        auto out = expectMatchesVoxelOracle(one, 2, 2, r.dzM);
        EXPECT_EQ(out.grid.grid().nx, 1u);
        // One input cell per block: nothing is outvoted.
        EXPECT_EQ(out.misclassifiedVolumeM3, 0.0);
        r.nx = 9;
        expectMatchesVoxelOracle(randomStacks(r), 2, 2, r.dzM);
        expectMatchesVoxelOracle(randomStacks(r), 4, 1, r.dzM);
        std::swap(r.nx, r.ny);
        expectMatchesVoxelOracle(randomStacks(r), 3, 3, r.dzM);
    }
}

TEST(GeneralizeTest, factorLargerThanTheGridGivesOneCellOverTheWholeGrid) {
    RandomStacksSpec r;
    r.nx = 3;
    r.ny = 2;
    const auto in = randomStacks(r);
    auto out = expectMatchesVoxelOracle(in, 10, 10, r.dzM);
    EXPECT_EQ(out.grid.grid().nx, 1u);
    EXPECT_EQ(out.grid.grid().ny, 1u);
    EXPECT_EQ(out.grid.grid().dx, 100.0);
    EXPECT_EQ(out.grid.grid().x0, in.grid().x0);
}

TEST(GeneralizeTest, allUnknownGivesEmptyStacksAndNoError) {
    StackBuildSpec spec;
    spec.grid = {0.0, 0.0, 1.0, 1.0, 5, 3, ""};
    auto in = buildStackGrid(spec, [](std::uint64_t, StackSink& s) {
        s.push(kUnknownMaterial, 4.0f); // dropped: unknown on top says nothing
    });
    auto out = generalize(in, {2, 2, 0});
    EXPECT_EQ(out.grid.intervalCount(), 0u);
    EXPECT_EQ(out.grid.grid().nx, 3u);
    EXPECT_EQ(out.misclassifiedVolumeM3, 0.0);
    EXPECT_EQ(out.knownVolumeM3, 0.0);
    EXPECT_EQ(out.misclassifiedShare(), 0.0);
}

TEST(GeneralizeTest, tiesGoToTheSmallestKnownIdAndUnknownWinsOnlyAlone) {
    StackBuildSpec spec;
    spec.grid = {0.0, 0.0, 1.0, 1.0, 2, 2, ""};
    for (int m = 1; m <= 3; ++m)
        spec.materials.add({"m" + std::to_string(m), "", {}});
    // Heights 0-1: 3, 3, unknown, unknown -> 3 (a known material wins a tie with unknown);
    // 1-2: unknown x3 and 1 -> unknown; 2-3: 3, 2, 2, 3 -> 2 (the smaller id of a tie).
    const MaterialId col[4][3] = {{3, 0, 3}, {3, 0, 2}, {0, 0, 2}, {0, 1, 3}};
    auto in = buildStackGrid(spec, [&](std::uint64_t c, StackSink& s) {
        for (int k = 0; k < 3; ++k)
            s.push(col[c][k], float(k + 1));
    });
    auto out = generalize(in, {2, 2, 0});
    const auto s = out.grid.stack(0);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.material[0], 3);
    EXPECT_EQ(s.material[1], kUnknownMaterial);
    EXPECT_EQ(s.material[2], 2);
    EXPECT_EQ(s.top[2], 3.0f);
    // Misclassified heights: 2 + 1 + 2 cells of 1 m on 1 m2 cells.
    EXPECT_DOUBLE_EQ(out.misclassifiedVolumeM3, 5.0);
    EXPECT_DOUBLE_EQ(out.knownVolumeM3, 7.0);
}

TEST(GeneralizeTest, hairThinAndZeroThicknessIntervals) {
    // Non-canonical input (a zero-thickness interval) straight from arrays, and 1e-7 m slivers.
    MaterialTable t;
    t.add({"a", "1", {}});
    t.add({"b", "2", {}});
    Grid2D g{0.0, 0.0, 1.0, 1.0, 2, 1, ""};
    const float sliver = std::nextafter(1.0f, 2.0f); // 1 + 1.2e-7 m
    std::vector<MaterialId> mat{1, 2, 1, /**/ 2, 1};
    std::vector<float> top{1.0f, 1.0f, 2.0f, /**/ sliver, 2.0f};
    OffsetArray off(3, OffsetWidth::Narrow32);
    off.set(0, 0);
    off.set(1, 3);
    off.set(2, 5);
    StackGrid in(g, 0.0, t, std::move(off), mat, top);
    auto out = generalize(in, {2, 1, 0});
    // Slabs: (0,1] a|b tie -> a; (1,sliver] a|b -> a; (sliver,2] a|a -> a.
    const auto s = out.grid.stack(0);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s.material[0], 1);
    EXPECT_EQ(s.top[0], 2.0f);
    EXPECT_NEAR(out.misclassifiedVolumeM3, double(sliver), 1e-12);
    EXPECT_EQ(generalize(canonicalize(in), {2, 1, 0}).grid, out.grid);

    // A sliver that wins: both cells hold b in a 1.2e-7 m slab.
    Grid2D g2{0.0, 0.0, 1.0, 1.0, 2, 1, ""};
    OffsetArray off2(3, OffsetWidth::Narrow32);
    off2.set(0, 0);
    off2.set(1, 3);
    off2.set(2, 6);
    StackGrid in2(g2, 0.0, t, std::move(off2), {1, 2, 1, 1, 2, 1},
                  {1.0f, sliver, 2.0f, 1.0f, sliver, 2.0f});
    const auto out2 = generalize(in2, {2, 1, 0});
    const auto s2 = out2.grid.stack(0);
    ASSERT_EQ(s2.size(), 3u);
    EXPECT_EQ(s2.material[1], 2);
    EXPECT_EQ(s2.top[1], sliver);
}

TEST(GeneralizeTest, stacksOfThousandsOfIntervals) {
    RandomStacksSpec r;
    r.nx = 4;
    r.ny = 3;
    r.maxIntervals = 3000;
    r.seed = 5;
    r.dzM = 0.25;
    auto out = expectMatchesVoxelOracle(randomStacks(r), 2, 2, r.dzM);
    EXPECT_GT(out.grid.maxStackSize(), 500u);
}

TEST(GeneralizeTest, flagsSurviveOnlyWhereTheWholeBlockHasThem) {
    RandomStacksSpec r;
    r.nx = 6;
    r.ny = 6;
    r.flags = true;
    r.seed = 3;
    const auto in = randomStacks(r);
    auto out = generalize(in, {2, 3, 0});
    ASSERT_EQ(out.grid.cellFlags().size(), out.grid.cellCount());
    int set = 0, clear = 0;
    for (std::uint32_t J = 0; J < 2; ++J)
        for (std::uint32_t I = 0; I < 3; ++I) {
            std::uint8_t all = 0xff;
            for (std::uint32_t j = 3 * J; j < 3 * J + 3; ++j)
                for (std::uint32_t i = 2 * I; i < 2 * I + 2; ++i)
                    all &= in.cellFlags()[in.grid().cellNumber({i, j})];
            EXPECT_EQ(out.grid.cellFlags()[out.grid.grid().cellNumber({I, J})], all);
            (all ? set : clear) += 1;
        }
    EXPECT_GT(clear, 0);
    EXPECT_TRUE(generalize(randomStacks({}), {2, 2, 0}).grid.cellFlags().empty());
}

TEST(GeneralizeTest, sameBytesForAnyThreadCount) {
    RandomStacksSpec r;
    r.nx = 90;
    r.ny = 70; // 45 x 35 = 1575 output cells: more than one builder chunk
    r.properties = true;
    r.flags = true;
    r.seed = 11;
    const auto in = randomStacks(r);
    auto one = generalize(in, {2, 2, 1});
    auto two = generalize(in, {2, 2, 2});
    EXPECT_EQ(one.grid, two.grid);
    EXPECT_EQ(one.misclassifiedVolumeM3, two.misclassifiedVolumeM3);
    EXPECT_EQ(one.knownVolumeM3, two.knownVolumeM3);
}
