// Congruence checks and the calls that make models congruent, each compared with the same
// operation done voxel by voxel (or point by point) on the dense model.

#include "strata/algebra/Congruence.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace strata::algebra {
namespace {

using Stack = std::vector<std::pair<MaterialId, float>>;

Grid2D grid(std::uint32_t nx, std::uint32_t ny, double x0 = 1000.0, double y0 = 2000.0,
            double d = 10.0, std::string srs = "EPSG:28992") {
    return {x0, y0, d, d, nx, ny, std::move(srs)};
}

MaterialTable threeMaterials() {
    MaterialTable t;
    t.add({"clay", "1", std::nullopt});
    t.add({"sand", "2", Rgb{1, 2, 3}});
    t.add({"peat", "3", std::nullopt});
    return t;
}

// A grid from explicit stacks (one per cell, bottom to top).
StackGrid fromStacks(const Grid2D& g, double zBase, const MaterialTable& t,
                     const std::vector<Stack>& stacks) {
    StackBuildSpec spec;
    spec.grid = g;
    spec.zBase = zBase;
    spec.materials = t;
    return buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        for (auto [m, top] : stacks[cell])
            sink.push(m, top);
    });
}

StackGrid layered(std::uint32_t nx, std::uint32_t ny, std::uint64_t seed = 3) {
    test::LayeredSpec s;
    s.nx = nx, s.ny = ny, s.nz = 30;
    s.dx = s.dy = 10.0;
    s.x0 = 1000.0, s.y0 = 2000.0;
    s.srs = "EPSG:28992";
    s.seed = seed;
    s.nodata = 255;
    return buildStacks(test::makeLayeredVolume(s));
}

// f_m at every voxel centre (dz = 0.5 m from zLow to zHigh) of every cell of `g`.
std::vector<MaterialId> sampleAll(const StackGrid& m, const Grid2D& g, double zLow, double zHigh,
                                  double dz) {
    std::vector<MaterialId> out;
    for (std::uint32_t j = 0; j < g.ny; ++j)
        for (std::uint32_t i = 0; i < g.nx; ++i)
            for (double z = zLow + dz / 2; z < zHigh; z += dz)
                out.push_back(m.sample({g.centreX(i), g.centreY(j), z}));
    return out;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const ValueError& e) {
        return e.what();
    }
    return "(no ValueError)";
}

TEST(CongruenceTest, srsIsComparedAsACrsNotAsText) {
    EXPECT_TRUE(sameSrs("EPSG:28992", "urn:ogc:def:crs:EPSG::28992"));
    EXPECT_TRUE(sameSrs("EPSG:28992", "http://www.opengis.net/def/crs/EPSG/0/28992"));
    EXPECT_FALSE(sameSrs("EPSG:28992", "EPSG:4326"));
    EXPECT_TRUE(sameSrs("", "EPSG:4326"));
    EXPECT_TRUE(sameSrs("EPSG:7415", ""));
    EXPECT_TRUE(sameSrs("my local grid", "my local grid"));
    EXPECT_FALSE(sameSrs("my local grid", "EPSG:28992"));
}

TEST(CongruenceTest, gridsWithinTheToleranceAreCongruent) {
    auto a = grid(4, 3);
    auto b = a;
    b.x0 += 0.5e-9 * a.dx;
    b.dy *= 1 + 0.5e-9;
    b.srs = "urn:ogc:def:crs:EPSG::28992";
    EXPECT_TRUE(compareGrids(a, b).congruent());
    b.x0 = a.x0 + 2e-9 * a.dx;
    auto d = compareGrids(a, b);
    EXPECT_TRUE(d.origin);
    EXPECT_FALSE(d.cellSize || d.counts || d.srs);
    ASSERT_EQ(d.details.size(), 1u);
    auto c = grid(4, 4, 1000, 2000, 10, "EPSG:4326");
    d = compareGrids(a, c);
    EXPECT_TRUE(d.counts && d.srs);
    EXPECT_FALSE(d.origin || d.cellSize);
    EXPECT_EQ(d.details[0], "4 x 3 cells against 4 x 4");
    EXPECT_EQ(d.details[1], "SRS EPSG:28992 against EPSG:4326");
}

TEST(CongruenceTest, requireCongruentNamesTheCallThatMatchesThem) {
    auto a = grid(8, 6);
    EXPECT_NO_THROW(requireCongruent(a, a, "a", "b"));
    // b coarser by 2: a is generalized.
    auto msg = messageOf([&] { requireCongruent(a, grid(4, 3, 1000, 2000, 20), "top", "base"); });
    EXPECT_EQ(msg, "top and base are not on the same grid: cell size 10 x 10 against 20 x 20; "
                   "8 x 6 cells against 4 x 3. generalize(top, factor = 2) gives top the cells "
                   "of base; then align(base, top) if the extents still differ");
    msg = messageOf([&] { requireCongruent(grid(2, 2, 1000, 2000, 30), a, "a", "b"); });
    EXPECT_NE(msg.find("generalize(b, factor = 3)"), std::string::npos) << msg;
    msg = messageOf([&] { requireCongruent(a, grid(8, 6, 1000, 2000, 25), "a", "b"); });
    EXPECT_NE(msg.find("no generalize factor"), std::string::npos) << msg;
    // Same cells, origin whole cells away: align.
    msg = messageOf([&] { requireCongruent(a, grid(8, 6, 1030, 1980), "a", "b"); });
    EXPECT_EQ(msg, "a and b are not on the same grid: origin (1000, 2000) against (1030, "
                   "1980). align(b, a) re-indexes b onto the grid of a (cropping, and padding "
                   "with empty stacks)");
    msg = messageOf([&] { requireCongruent(a, grid(9, 6), "a", "b"); });
    EXPECT_NE(msg.find("align(b, a)"), std::string::npos) << msg;
    msg = messageOf([&] { requireCongruent(a, grid(8, 6, 1002.5, 2000), "a", "b"); });
    EXPECT_NE(msg.find("0.25 x 0 cells off whole cells, so align cannot match them"),
              std::string::npos)
        << msg;
    msg =
        messageOf([&] { requireCongruent(a, grid(8, 6, 1000, 2000, 10, "EPSG:4326"), "a", "b"); });
    EXPECT_NE(msg.find("SRS EPSG:28992 against EPSG:4326. Convert one"), std::string::npos) << msg;
    // The StackGrid overload checks the same grids.
    auto m = layered(3, 2);
    EXPECT_NO_THROW(requireCongruent(m, m, "m", "m"));
}

// align against the dense oracle: every cell of the target either holds the source column
// at the same world position or is empty.
TEST(CongruenceTest, alignMatchesReindexedVoxelsForEveryOffset) {
    const auto model = layered(5, 4);
    const auto spec = defaultVoxelSpec(model);
    const auto dense = toVoxels(model, spec);
    const auto& g = model.grid();
    for (std::uint32_t nx : {1u, 3u, 7u})
        for (std::uint32_t ny : {1u, 4u})
            for (int ox = -8; ox <= 6; ++ox)
                for (int oy = -5; oy <= 5; ++oy) {
                    auto target = grid(nx, ny, g.x0 + ox * g.dx, g.y0 + oy * g.dy);
                    auto r = align(model, target);
                    ASSERT_EQ(r.grid(), target);
                    ASSERT_TRUE(r.isCanonical());
                    auto got = toVoxels(r, spec);
                    for (std::uint32_t j = 0; j < ny; ++j)
                        for (std::uint32_t i = 0; i < nx; ++i)
                            for (std::uint32_t k = 0; k < spec.nz; ++k) {
                                const int si = int(i) + ox, sj = int(j) + oy;
                                const bool inside =
                                    si >= 0 && sj >= 0 && si < int(g.nx) && sj < int(g.ny);
                                const auto want = inside ? dense.label(si, sj, k) : spec.nodata;
                                ASSERT_EQ(got.label(i, j, k), want)
                                    << nx << "x" << ny << " offset " << ox << "," << oy;
                            }
                }
}

TEST(CongruenceTest, alignKeepsPropertiesFlagsAndTheSourceSrs) {
    auto t = threeMaterials();
    StackBuildSpec spec;
    spec.grid = grid(2, 1);
    spec.zBase = -10;
    spec.materials = t;
    spec.properties = {{"density", "kg/m3"}};
    spec.cellFlags = true;
    auto m = buildStackGrid(spec, [](std::uint64_t cell, StackSink& sink) {
        float p[1] = {float(cell) + 0.5f};
        sink.push(1, 1.0f + float(cell), p);
        p[0] = 7;
        sink.push(2, 1e4f, p);
        sink.setFlags(cell == 1 ? kCellFlagBorehole : 0);
    });
    auto target = grid(3, 1, 1010, 2000, 10, "");
    auto r = align(m, target);
    EXPECT_EQ(r.grid().srs, "EPSG:28992");
    ASSERT_EQ(r.properties().size(), 1u);
    EXPECT_EQ(r.properties()[0].values, (std::vector<float>{1.5f, 7.0f}));
    EXPECT_EQ(r.cellFlags()[0], kCellFlagBorehole);
    EXPECT_EQ(r.stack(std::uint64_t(1)).size(), 0u);
    EXPECT_EQ(r.zBase(), -10);
    // Disjoint target: every stack empty.
    auto far = align(m, grid(2, 2, 5000, 2000));
    EXPECT_EQ(far.intervalCount(), 0u);
}

TEST(CongruenceTest, alignRefusesWhatWholeCellsCannotMatch) {
    auto m = layered(3, 3);
    auto msg = messageOf([&] { align(m, grid(3, 3, 1003, 2000)); });
    EXPECT_NE(msg.find("is 0.3 x 0 cells off the model's cell corners"), std::string::npos) << msg;
    msg = messageOf([&] { align(m, grid(3, 3, 1000, 2000, 20)); });
    EXPECT_NE(msg.find("differ in cell size 10 x 10 against 20 x 20"), std::string::npos) << msg;
    msg = messageOf([&] { align(m, grid(3, 3, 1000, 2000, 10, "EPSG:4326")); });
    EXPECT_NE(msg.find("SRS EPSG:28992 against EPSG:4326"), std::string::npos) << msg;
    // Within the tolerance counts as whole cells.
    EXPECT_NO_THROW(align(m, grid(3, 3, 1010 + 1e-10, 2000)));
}

TEST(CongruenceTest, mergeKeepsTheFirstTableAndAppendsTheRest) {
    auto a = threeMaterials();
    MaterialTable b;
    b.add({"peat", "3", Rgb{9, 9, 9}}); // same name and code as a's 3 (colour ignored)
    b.add({"sand", "S", std::nullopt}); // same name, other code: a new material
    b.add({"gravel", "4", std::nullopt});
    b.add({"gravel", "4", std::nullopt}); // repeated in b: one merged material
    b.add({"clay", "1", std::nullopt});
    auto m = mergeMaterials(a, b);
    ASSERT_EQ(m.table.size(), 6u);
    for (std::size_t id = 0; id < a.size(); ++id)
        EXPECT_EQ(m.table.entries()[id], a.entries()[id]);
    EXPECT_EQ(m.remap, (std::vector<MaterialId>{0, 3, 4, 5, 5, 1}));
    EXPECT_EQ(m.table.at(4).code, "S");
    EXPECT_EQ(m.table.at(5).name, "gravel");
    auto self = mergeMaterials(a, a);
    EXPECT_EQ(self.table, a);
    EXPECT_EQ(self.remap, (std::vector<MaterialId>{0, 1, 2, 3}));
}

TEST(CongruenceTest, remapMatchesPointByPointAndMergesEqualNeighbours) {
    const auto model = layered(6, 5, 11);
    const auto& g = model.grid();
    MaterialTable t;
    t.add({"low", "L", std::nullopt});
    t.add({"high", "H", std::nullopt});
    std::vector<MaterialId> remap(model.materials().size());
    for (std::size_t id = 1; id < remap.size(); ++id)
        remap[id] = MaterialId(1 + id % 2);
    auto r = remapMaterials(model, remap, t);
    EXPECT_TRUE(r.isCanonical());
    EXPECT_EQ(r.materials(), t);
    EXPECT_LE(r.intervalCount(), model.intervalCount());
    auto before = sampleAll(model, g, model.zBase() - 1, model.zBase() + 16, 0.5);
    auto after = sampleAll(r, g, model.zBase() - 1, model.zBase() + 16, 0.5);
    ASSERT_EQ(before.size(), after.size());
    for (std::size_t k = 0; k < before.size(); ++k)
        ASSERT_EQ(after[k], remap[before[k]]) << k;
    // All to unknown: an all-unknown model is empty stacks.
    std::vector<MaterialId> none(model.materials().size(), kUnknownMaterial);
    EXPECT_EQ(remapMaterials(model, none, t).intervalCount(), 0u);
    EXPECT_NE(messageOf([&] {
                  remapMaterials(model, std::vector<MaterialId>{0}, t);
              }).find("give one new id per material id"),
              std::string::npos);
    remap[1] = 9;
    EXPECT_NE(messageOf([&] { remapMaterials(model, remap, t); }).find("maps to id 9"),
              std::string::npos);
}

// rebase against the dense oracle: the same material at every world height above both
// bases, unknown below the new one.
TEST(CongruenceTest, rebaseKeepsEveryWorldHeightAboveTheNewBase) {
    const auto model = layered(4, 3, 5);
    const auto& g = model.grid();
    const double z0 = model.zBase();
    for (double newBase :
         {z0 - 7.25, z0 - 0.5, z0, z0 + 1e-7, z0 + 0.5, z0 + 3.75, z0 + 14.9, z0 + 100}) {
        auto r = rebase(model, newBase);
        EXPECT_EQ(r.zBase(), newBase);
        EXPECT_TRUE(r.isCanonical());
        auto before = sampleAll(model, g, z0 - 8, z0 + 16, 0.25);
        auto after = sampleAll(r, g, z0 - 8, z0 + 16, 0.25);
        std::size_t k = 0;
        for (std::uint32_t c = 0; c < g.cellCount(); ++c)
            for (double z = z0 - 8 + 0.125; z < z0 + 16; z += 0.25, ++k)
                ASSERT_EQ(after[k], z > newBase ? before[k] : kUnknownMaterial)
                    << "base " << newBase << " z " << z;
    }
    EXPECT_EQ(rebase(model, z0 + 1000).intervalCount(), 0u);
    EXPECT_THROW(rebase(model, std::nan("")), ValueError);
}

TEST(CongruenceTest, rebaseByWholeVoxelsGivesTheShiftedVoxels) {
    const auto model = layered(3, 2, 8);
    const auto spec = defaultVoxelSpec(model);
    const auto dense = toVoxels(model, spec);
    for (int layers : {-4, 0, 3}) {
        auto r = rebase(model, model.zBase() - layers * spec.dz);
        ASSERT_TRUE(r.voxelSource());
        auto s2 = defaultVoxelSpec(r);
        ASSERT_EQ(int(s2.nz), int(spec.nz) + layers);
        auto got = toVoxels(r, s2);
        for (std::uint32_t j = 0; j < 2; ++j)
            for (std::uint32_t i = 0; i < 3; ++i)
                for (std::uint32_t k = 0; k < s2.nz; ++k) {
                    const int src = int(k) - layers;
                    const auto want = src >= 0 ? dense.label(i, j, src) : spec.nodata;
                    ASSERT_EQ(got.label(i, j, k), want) << layers << " " << k;
                }
    }
}

TEST(CongruenceTest, rebaseHandlesHairThinAndThousandsOfIntervals) {
    auto t = threeMaterials();
    Stack thin = {{1, 1.0f}, {2, 1.0000001f}, {3, 2.0f}};
    Stack many;
    for (int k = 1; k <= 5000; ++k)
        many.push_back({MaterialId(1 + k % 3), float(k) * 0.01f});
    Stack unknownFirst = {{0, 1.0f}, {1, 2.0f}};
    auto m = fromStacks(grid(4, 1), 0.0, t, {thin, many, {}, unknownFirst});
    auto low = rebase(m, -2.0);
    // 2 m higher above the base the float spacing (2.4e-7 m) exceeds the hair-thin interval,
    // which vanishes, as documented; the stack stays canonical.
    EXPECT_TRUE(low.isCanonical());
    ASSERT_EQ(low.stack(std::uint64_t(0)).size(), 3u);
    EXPECT_EQ(low.stack(std::uint64_t(0)).material[0], kUnknownMaterial);
    EXPECT_EQ(low.stack(std::uint64_t(0)).material[2], 3);
    // Closer to the base the spacing shrinks and it stays.
    auto high = rebase(m, 0.5);
    ASSERT_EQ(high.stack(std::uint64_t(0)).size(), 3u);
    EXPECT_EQ(high.stack(std::uint64_t(0)).material[1], 2);
    EXPECT_GT(high.stack(std::uint64_t(0)).top[1], high.stack(std::uint64_t(0)).top[0]);
    EXPECT_EQ(low.stack(std::uint64_t(1)).size(), 5001u);
    EXPECT_EQ(low.stack(std::uint64_t(2)).size(), 0u); // empty stays empty
    EXPECT_EQ(low.stack(std::uint64_t(3)).size(), 2u); // the unknown extends down
    EXPECT_FLOAT_EQ(low.stack(std::uint64_t(3)).top[0], 3.0f);
    // Cut exactly at a top: nothing of zero thickness remains.
    auto cut = rebase(m, 1.0);
    EXPECT_TRUE(cut.isCanonical());
    ASSERT_EQ(cut.stack(std::uint64_t(0)).size(), 2u);
    EXPECT_EQ(cut.stack(std::uint64_t(0)).material[0], 2);
    EXPECT_EQ(cut.stack(std::uint64_t(1)).size(), 5000u - 100u);
    EXPECT_EQ(cut.stack(std::uint64_t(3)).size(), 1u);
}

} // namespace
} // namespace strata::algebra
