// QuadStack construction, sampling and extraction against the StackGrid it was built from.

#include "strata/quadstack/QuadStack.hpp"

#include "algebra/RandomStacks.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/io/ModelFormats.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace strata::quadstack {
namespace {

// Every voxel centre (and the boundaries and just above the top) of every cell: the QuadStack
// answers as the grid does, the accessor as the QuadStack, and the stack extracts exactly.
void expectSameEverywhere(const StackGrid& g, const QuadStack& qs) {
    ASSERT_NO_THROW(qs.validate());
    Accessor acc(qs);
    std::vector<MaterialId> mats;
    std::vector<float> tops;
    for (std::uint32_t j = 0; j < g.grid().ny; ++j)
        for (std::uint32_t i = 0; i < g.grid().nx; ++i) {
            auto s = g.stack(CellIndex{i, j});
            qs.stackAt(i, j, mats, tops);
            ASSERT_EQ(mats.size(), s.size()) << "cell " << i << "," << j;
            for (std::size_t k = 0; k < s.size(); ++k) {
                ASSERT_EQ(mats[k], s.material[k]);
                ASSERT_EQ(tops[k], s.top[k]);
            }
            std::vector<double> zs = {-1.0, 0.0};
            float below = 0.0f;
            for (float t : s.top) {
                zs.push_back(0.5 * (double(below) + double(t)));
                zs.push_back(double(t));
                zs.push_back(std::nextafter(t, 1e30f));
                below = t;
            }
            zs.push_back(double(below) + 1.0);
            for (double z : zs) {
                const MaterialId want = s.materialAt(z);
                ASSERT_EQ(qs.sampleCell(i, j, z), want) << "cell " << i << "," << j << " z " << z;
                ASSERT_EQ(acc.sampleCell(i, j, z), want);
            }
        }
}

StackGrid layered(std::uint32_t nx, std::uint32_t ny, std::uint32_t layers, std::uint32_t lenses,
                  std::uint64_t seed = 3) {
    test::LayeredSpec spec;
    spec.nx = nx, spec.ny = ny, spec.nz = 60, spec.layers = layers, spec.lenses = lenses;
    spec.seed = seed;
    return buildStacks(test::makeLayeredVolume(spec));
}

TEST(QuadStackBuild, LayeredModelRoundTripsAndPropagates) {
    const StackGrid g = layered(37, 23, 8, 5);
    BuildStats stats;
    const QuadStack qs = buildQuadStack(g, {}, &stats);
    expectSameEverywhere(g, qs);
    EXPECT_EQ(qs.toStackGrid(), g);
    EXPECT_EQ(qs.intervalCount(), g.intervalCount());
    EXPECT_GT(stats.propagated, 0u);
    // Layers common to the whole model live in the root.
    const Node& root = qs.nodes()[0];
    std::uint32_t rootTerminals = 0;
    for (std::uint32_t e = root.entryBegin; e < root.entryBegin + root.entryCount; ++e)
        rootTerminals += qs.entryMaterials()[e] != kStar;
    EXPECT_GT(rootTerminals, 0u);
    EXPECT_LT(qs.terminalEntryCount(), g.intervalCount() / 4);
    // Voxel-derived heights are stored on the voxel grid.
    EXPECT_EQ(qs.heightfields().step(), 0.5);
    EXPECT_LT(qs.memoryUsage().totalBytes(), g.memoryUsage().totalBytes());
}

TEST(QuadStackBuild, RandomStacksEveryBlockSize) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
        for (std::uint32_t block : {1u, 3u, 8u}) {
            test::RandomStacksSpec r;
            r.nx = 5 + std::uint32_t(seed), r.ny = 3 + std::uint32_t(seed % 4);
            r.materials = std::uint32_t(1 + seed % 3);
            r.maxIntervals = 7;
            r.seed = seed;
            r.flags = seed % 2 == 0;
            const StackGrid g = test::randomStacks(r);
            BuildOptions o;
            o.blockSize = block;
            const QuadStack qs = buildQuadStack(g, o);
            expectSameEverywhere(g, qs);
            EXPECT_EQ(qs.toStackGrid(), g);
        }
}

TEST(QuadStackBuild, SingleGstackIsATreeOfDepthOne) {
    StackBuildSpec spec;
    spec.grid = {0, 0, 10, 10, 9, 6, ""};
    spec.materials.add({"sand", "1", std::nullopt});
    spec.materials.add({"clay", "2", std::nullopt});
    const StackGrid g = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        s.push(1, 1.0f + float(c % 5) * 0.25f);
        s.push(2, 4.0f + float(c % 7) * 0.125f);
    });
    const QuadStack qs = buildQuadStack(g);
    ASSERT_EQ(qs.nodes().size(), 1u);
    EXPECT_EQ(qs.nodes()[0].entryCount, 2u);
    expectSameEverywhere(g, qs);
}

TEST(QuadStackBuild, OneCellPerLeaf) {
    // Every stack differs from its neighbours: subdivision goes down to single cells.
    StackBuildSpec spec;
    spec.grid = {0, 0, 1, 1, 8, 5, ""};
    for (int m = 1; m <= 40; ++m) spec.materials.add({"m" + std::to_string(m), "", std::nullopt});
    const StackGrid g = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        s.push(MaterialId(1 + c), 2.0f);
        s.push(MaterialId(1 + (c + 1) % 40), 3.0f);
    });
    BuildStats stats;
    const QuadStack qs = buildQuadStack(g, {}, &stats);
    EXPECT_EQ(stats.leaves, g.cellCount());
    expectSameEverywhere(g, qs);
}

TEST(QuadStackBuild, ExtremeCases) {
    // A 1-cell grid, empty stacks, huge coordinates, hair-thin intervals and a stack of
    // thousands of intervals.
    StackBuildSpec one;
    one.grid = {2.5e6, 6.1e6, 25, 25, 1, 1, "EPSG:28992"};
    one.zBase = -1.0e4;
    one.materials.add({"a", "", std::nullopt});
    one.materials.add({"b", "", std::nullopt});
    const StackGrid single = buildStackGrid(one, [](std::uint64_t, StackSink& s) {
        float t = 0.0f;
        for (int k = 0; k < 3000; ++k) {
            t = k % 2 ? std::nextafter(t, 1e30f) : t + 3.0f; // 1-ulp intervals at 9 km
            s.push(MaterialId(1 + k % 2), t);
        }
    });
    ASSERT_EQ(single.intervalCount(), 3000u);
    const QuadStack qs1 = buildQuadStack(single);
    expectSameEverywhere(single, qs1);
    EXPECT_EQ(qs1.sample({2.5e6 + 12.0, 6.1e6 + 1.0, -1.0e4 + 1.5}), 1);

    StackBuildSpec holes = one;
    holes.grid.nx = 7, holes.grid.ny = 4;
    const StackGrid sparse = buildStackGrid(holes, [](std::uint64_t c, StackSink& s) {
        if (c % 3 == 0) return; // no intervals: all unknown
        s.push(MaterialId(1 + c % 2), 5.0f);
        s.push(0, 6.0f);
        s.push(2, 7.5f);
    });
    expectSameEverywhere(sparse, buildQuadStack(sparse));

    for (auto [nx, ny] : {std::pair{1u, 37u}, std::pair{37u, 1u}, std::pair{13u, 7u}}) {
        test::RandomStacksSpec r;
        r.nx = nx, r.ny = ny, r.seed = nx * 100 + ny;
        const StackGrid g = test::randomStacks(r);
        expectSameEverywhere(g, buildQuadStack(g));
    }
}

TEST(QuadStackBuild, QuantisedHeightsWithinHalfAQuantum) {
    StackBuildSpec spec;
    spec.grid = {0, 0, 10, 10, 21, 17, ""};
    spec.materials.add({"a", "", std::nullopt});
    spec.materials.add({"b", "", std::nullopt});
    spec.materials.add({"c", "", std::nullopt});
    const StackGrid g = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        const double x = double(c % 21), y = double(c / 21);
        s.push(1, float(3.0 + std::sin(x * 0.3) + 0.01 * y));
        s.push(2, float(3.004 + std::sin(x * 0.3) + 0.01 * y)); // thinner than q: vanishes
        s.push(3, float(7.0 + 0.5 * std::cos(y * 0.2) * std::sqrt(x + 1.0)));
    });
    for (double q : {0.01, 0.05, 0.5}) {
        BuildOptions o;
        o.quantumM = q;
        BuildStats stats;
        const QuadStack qs = buildQuadStack(g, o, &stats);
        EXPECT_LE(stats.maxQuantizationErrorM, q / 2);
        EXPECT_GT(stats.quantizedRemoved, 0u);
        const StackGrid quantised = quantizeHeights(g, q);
        expectSameEverywhere(quantised, qs);
        for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
            // The top of every stack moved by at most q/2.
            auto a = g.stack(c), b = quantised.stack(c);
            EXPECT_LE(std::fabs(double(a.top.back()) - double(b.top.back())), q / 2 + 1e-9);
        }
    }
}

TEST(QuadStackBuild, PropertiesAreLeftOutAndFlagsKept) {
    test::RandomStacksSpec r;
    r.properties = true;
    r.flags = true;
    const StackGrid g = test::randomStacks(r);
    const QuadStack qs = buildQuadStack(g);
    const StackGrid back = qs.toStackGrid();
    EXPECT_TRUE(back.properties().empty());
    EXPECT_EQ(std::vector<std::uint8_t>(back.cellFlags().begin(), back.cellFlags().end()),
              std::vector<std::uint8_t>(g.cellFlags().begin(), g.cellFlags().end()));
    for (std::uint64_t c = 0; c < g.cellCount(); ++c)
        for (std::size_t k = 0; k < g.stack(c).size(); ++k)
            EXPECT_EQ(back.sample({g.grid().centreX(std::uint32_t(c % g.grid().nx)),
                                   g.grid().centreY(std::uint32_t(c / g.grid().nx)),
                                   g.zBase() + double(g.stack(c).top[k])}),
                      g.stack(c).material[k]);
}

TEST(QuadStackBuild, BatchedSamplingAndBoxes) {
    const StackGrid g = layered(30, 26, 6, 4, 9);
    const QuadStack qs = buildQuadStack(g);
    std::mt19937_64 rng(5);
    std::vector<Point3> pts(20000);
    const Grid2D& gr = g.grid();
    for (auto& p : pts) {
        p.x = gr.x0 - 50 + double(rng() % 100000) / 100000.0 * (gr.nx * gr.dx + 100);
        p.y = gr.y0 - 50 + double(rng() % 100000) / 100000.0 * (gr.ny * gr.dy + 100);
        p.z = g.zBase() - 2 + double(rng() % 100000) / 100000.0 * 40;
    }
    std::vector<MaterialId> a(pts.size()), b(pts.size());
    g.sample(pts, a);
    qs.sample(pts, b);
    EXPECT_EQ(a, b);
    const StackGrid box = qs.extract(3, 5, 11, 7);
    EXPECT_EQ(box.grid().nx, 11u);
    EXPECT_EQ(box.grid().x0, gr.x0 + 3 * gr.dx);
    for (std::uint32_t j = 0; j < 7; ++j)
        for (std::uint32_t i = 0; i < 11; ++i) {
            auto s = box.stack(CellIndex{i, j}), t = g.stack(CellIndex{i + 3, j + 5});
            EXPECT_TRUE(std::equal(s.top.begin(), s.top.end(), t.top.begin(), t.top.end()));
        }
    EXPECT_THROW(qs.extract(25, 0, 6, 1), ValueError);
}

// The bundled GeoTOP sample at every voxel centre, and a larger layered model at a million
// random points, against the stacks the QuadStack was built from.
TEST(QuadStackBuild, SampleModelAtEveryVoxelAndMillionsOfRandomPoints) {
    const StackGrid sample = io::readModel(STRATA_SOURCE_DIR "/samples/geotop_sample.nc");
    const QuadStack qs = buildQuadStack(sample);
    ASSERT_TRUE(sample.voxelSource());
    const auto& src = *sample.voxelSource();
    const Grid2D& gr = sample.grid();
    std::vector<Point3> centres;
    for (std::uint32_t k = 0; k < src.nz; ++k)
        for (std::uint32_t j = 0; j < gr.ny; ++j)
            for (std::uint32_t i = 0; i < gr.nx; ++i)
                centres.push_back({gr.centreX(i), gr.centreY(j),
                                   sample.zBase() + (double(k) + 0.5) * src.dz});
    std::vector<MaterialId> a(centres.size()), b(centres.size());
    sample.sample(centres, a);
    qs.sample(centres, b);
    EXPECT_EQ(a, b);

    const StackGrid big = layered(120, 90, 9, 6, 11);
    const QuadStack qsBig = buildQuadStack(big);
    std::mt19937_64 rng(17);
    const Grid2D& g = big.grid();
    std::uniform_real_distribution<double> x(g.x0, g.x0 + g.nx * g.dx), y(g.y0, g.y0 + g.ny * g.dy),
        z(big.zBase() - 1.0, big.zBase() + big.maxTop() + 1.0);
    std::vector<Point3> pts(1 << 20);
    for (auto& p : pts) p = {x(rng), y(rng), z(rng)};
    a.resize(pts.size());
    b.resize(pts.size());
    big.sample(pts, a);
    qsBig.sample(pts, b);
    EXPECT_EQ(a, b);
    std::size_t known = 0;
    for (auto m : a) known += m != kUnknownMaterial;
    EXPECT_GT(known, pts.size() / 2); // most points fall inside the model
}

TEST(QuadStackBuild, BadInputAndCorruptParts) {
    test::RandomStacksSpec r;
    const StackGrid g = test::randomStacks(r);
    BuildOptions o;
    o.blockSize = 0;
    EXPECT_THROW(buildQuadStack(g, o), ValueError);
    o.blockSize = 8;
    o.quantumM = std::nan("");
    EXPECT_THROW(buildQuadStack(g, o), ValueError);

    const QuadStack qs = buildQuadStack(layered(9, 9, 5, 3));
    auto rebuild = [&](auto edit) {
        std::vector<Node> nodes(qs.nodes().begin(), qs.nodes().end());
        std::vector<MaterialId> mats(qs.entryMaterials().begin(), qs.entryMaterials().end());
        std::vector<std::uint32_t> hfs(qs.entryHeightfields().begin(), qs.entryHeightfields().end());
        std::vector<std::uint32_t> owners(qs.heightfieldOwners().begin(),
                                          qs.heightfieldOwners().end());
        edit(nodes, mats, hfs, owners);
        return QuadStack(qs.grid(), qs.zBase(), qs.materials(), nodes, mats, hfs, owners,
                         qs.heightfields());
    };
    EXPECT_NO_THROW(rebuild([](auto&, auto&, auto&, auto&) {}).validate());
    ASSERT_FALSE(qs.nodes()[0].isLeaf());
    EXPECT_THROW(rebuild([](auto& n, auto&, auto&, auto&) { n[0].firstChild = 0; }).validate(),
                 ValueError);
    EXPECT_THROW(rebuild([](auto& n, auto&, auto&, auto&) { n[1].firstChild = 1; }).validate(),
                 ValueError);
    EXPECT_THROW(rebuild([](auto&, auto&, auto&, auto& own) { own.back() = 1u << 30; }).validate(),
                 ValueError);
    EXPECT_THROW(rebuild([](auto&, auto& m, auto&, auto&) { m[0] = 999; }).validate(), ValueError);
    EXPECT_THROW(rebuild([](auto&, auto&, auto& h, auto&) { h[0] = 1u << 30; }).validate(),
                 ValueError);
    EXPECT_THROW(rebuild([](auto& n, auto&, auto&, auto&) { n.back().entryCount = 1u << 30; })
                     .validate(),
                 ValueError);
}

} // namespace
} // namespace strata::quadstack
