#include "strata/algebra/Overlay.hpp"

#include "algebra/AlgebraOracle.hpp"
#include "strata/algebra/MaterialRef.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

// Result table holding every input's material names, and each input's id -> result id.
struct NameMap {
    MaterialTable table;
    std::vector<std::vector<MaterialId>> ids;
    explicit NameMap(const std::vector<const StackGrid*>& inputs) {
        for (auto* in : inputs) {
            ids.emplace_back();
            for (const auto& m : in->materials().entries())
                ids.back().push_back(ids.back().empty() ? kUnknownMaterial
                                                        : findOrAddMaterial(table, m.name));
        }
    }
};

// Priority overlay: the highest-numbered input that is known wins; with two inputs whose
// second is water, this is thesis equation 4.3 (water wins over ground).
OverlayRule lastKnownWins(const NameMap& names) {
    return [&names](const OverlayPiece& p) {
        for (std::size_t i = p.material.size(); i-- > 0;)
            if (p.material[i] != kUnknownMaterial)
                return names.ids[i][p.material[i]];
        return kUnknownMaterial;
    };
}

// The same overlay on a dense sampling of every input at voxels of dz from zBase.
StackGrid voxelOverlay(const std::vector<const StackGrid*>& inputs, double zBase, double dz,
                       std::uint32_t nz) {
    NameVolume out;
    out.grid = inputs[0]->grid();
    out.zBase = zBase;
    out.dz = dz;
    out.nz = nz;
    out.labels.assign(out.grid.cellCount() * nz, 0);
    for (auto* in : inputs) {
        const auto s = sampleNames(*in, zBase, dz, nz);
        for (std::size_t v = 0; v < s.labels.size(); ++v)
            if (s.labels[v])
                out.labels[v] = out.intern(s.names[s.labels[v]]);
    }
    return stacksOf(out);
}

void expectOracle(const std::vector<const StackGrid*>& inputs, double dz, std::uint32_t nz,
                  unsigned threads = 0) {
    NameMap names(inputs);
    OverlayOptions options;
    options.threads = threads;
    const auto r = overlay(inputs, names.table, lastKnownWins(names), options);
    EXPECT_TRUE(r.isCanonical());
    EXPECT_NO_THROW(r.validate());
    double zBase = inputs[0]->zBase();
    for (auto* in : inputs)
        zBase = std::min(zBase, in->zBase());
    EXPECT_EQ(r.zBase(), zBase);
    EXPECT_EQ(fieldDifference(r, voxelOverlay(inputs, zBase, dz, nz)), "");
}

StackGrid water(VoxelVolume vol) {
    vol.legend[1] = Material{"water", "", std::nullopt};
    return buildStacks(vol);
}

} // namespace

TEST(OverlayTest, waterWinsOverGroundAsTheVoxelOracleSays) {
    // Ground from -10 m, water from -9.75 m: boundaries a quarter voxel apart.
    const auto ground = buildStacks(randomRuns(7, 6, 40, 3, 4, 1, 0.5, -10.0));
    const auto wet = water(randomRuns(7, 6, 40, 1, 6, 2, 0.5, -9.75));
    expectOracle({&ground, &wet}, 0.25, 81);
    // A third input based lower moves the result's base.
    const auto deep = buildStacks(randomRuns(7, 6, 8, 2, 3, 3, 0.5, -10.5));
    expectOracle({&ground, &wet, &deep}, 0.25, 83);
    expectOracle({&deep, &wet, &ground}, 0.25, 83);
}

TEST(OverlayTest, theSameBytesOnAnyThreadCount) {
    const auto a = buildStacks(randomRuns(40, 30, 30, 3, 4, 4, 0.5, -10.0));
    const auto b = water(randomRuns(40, 30, 30, 1, 6, 5, 0.5, -9.75));
    std::vector<const StackGrid*> inputs{&a, &b};
    NameMap names(inputs);
    OverlayOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_EQ(overlay(inputs, names.table, lastKnownWins(names), one),
              overlay(inputs, names.table, lastKnownWins(names), two));
}

TEST(OverlayTest, exhaustiveOnTwoCellsOfThreeVoxels) {
    SerialScope serial;
    for (std::uint64_t number = 0; number < 729; ++number) {
        SCOPED_TRACE(number);
        const auto a = buildStacks(enumeratedVolume(2, 1, 3, 2, number));
        auto vb = enumeratedVolume(2, 1, 3, 2, (number * 37 + 11) % 729);
        vb.geometry.zBase = 0.25;
        const auto b = buildStacks(vb);
        expectOracle({&a, &b}, 0.25, 7);
        expectOracle({&b, &a}, 0.25, 7);
    }
}

TEST(OverlayTest, thousandsOfIntervalsAndThinGrids) {
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 4u}, std::pair{4u, 1u}}) {
        const auto a = buildStacks(randomRuns(nx, ny, 5000, 3, 2, 6, 0.5, -10.0));
        const auto b = buildStacks(randomRuns(nx, ny, 5000, 2, 3, 7, 0.5, -10.25));
        ASSERT_GT(a.maxStackSize(), 1000u);
        expectOracle({&a, &b}, 0.25, 10001);
    }
}

TEST(OverlayTest, rulesSeeEachInputsProperties) {
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    const auto a = handGrid(g, 0.0, namedTable({"clay"}), {{{1, 1.0f, {5.0f}}, {1, 2.0f, {50.0f}}}},
                            {{"density", ""}});
    const auto b = handGrid(g, 0.0, namedTable({"x"}), {{{0, 0.5f}, {1, 3.0f}}});
    MaterialTable t = namedTable({"light", "heavy", "outside"});
    std::vector<const StackGrid*> inputs{&a, &b};
    std::vector<std::pair<double, double>> seen;
    const auto r = overlay(inputs, t,
                           [&](const OverlayPiece& p) -> MaterialId {
                               EXPECT_TRUE(p.properties[1].empty()); // b has no columns
                               if (p.properties[0].empty())
                                   return 3;
                               return p.properties[0][0] > 10.0f ? 2 : 1;
                           },
                           {.sliverM = 1e-4, .threads = 1});
    const auto st = r.stack(0);
    ASSERT_EQ(st.size(), 3u);
    EXPECT_EQ(st.material[0], 1);
    EXPECT_EQ(st.top[0], 1.0f);
    EXPECT_EQ(st.material[1], 2);
    EXPECT_EQ(st.top[1], 2.0f);
    EXPECT_EQ(st.material[2], 3); // above a's stack but inside b's
    EXPECT_EQ(st.top[2], 3.0f);
}

TEST(OverlayTest, boundariesAHairApartSnapUnlessToleranceIsZero) {
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    MaterialTable t = namedTable({"ground", "water", "clay"});
    auto rule = [](const OverlayPiece& p) -> MaterialId {
        const MaterialId a = p.material[0], b = p.material[1];
        return b == 2 && (a == 1 || a == 0) ? MaterialId(2) : a;
    };
    const auto a = handGrid(g, 0.0, t, {{{1, 1.0f}}});
    std::vector<const StackGrid*> inputs;
    {
        // Water surface 1.2e-7 m above the ground surface.
        const auto b = handGrid(g, 0.0, t, {{{0, 0.5f}, {2, std::nextafter(1.0f, 2.0f)}}});
        inputs = {&a, &b};
        const auto snapped = overlay(inputs, t, rule);
        ASSERT_EQ(snapped.intervalCount(), 2u);
        EXPECT_EQ(snapped.tops()[1], 1.0f);
        const auto exact = overlay(inputs, t, rule, {.sliverM = 0.0, .threads = 0});
        ASSERT_EQ(exact.intervalCount(), 2u);
        EXPECT_EQ(exact.tops()[1], std::nextafter(1.0f, 2.0f));
    }
    {
        // Water based 1e-7 m above the ground's base, in its own z_base frame.
        const auto b = handGrid(g, 1e-7, t, {{{2, 1.0f}}});
        inputs = {&a, &b};
        const auto snapped = overlay(inputs, t, rule);
        ASSERT_EQ(snapped.intervalCount(), 1u);
        EXPECT_EQ(snapped.tops()[0], 1.0f);
        EXPECT_EQ(snapped.materialIds()[0], 2);
        const auto exact = overlay(inputs, t, rule, {.sliverM = 0.0, .threads = 0});
        ASSERT_EQ(exact.intervalCount(), 2u);
        EXPECT_EQ(exact.tops()[0], float(1e-7));
        EXPECT_EQ(exact.tops()[1], float(1.0 + 1e-7));
    }
    {
        // An input's own hair-thin interval survives even where another input's boundary
        // lies within the tolerance of both of its ends.
        const auto thin = handGrid(g, 0.0, t, {{{1, 0.01f}, {3, 0.0100001f}, {1, 1.0f}}});
        const auto b = handGrid(g, 0.0, t, {{{2, 0.01000005f}}});
        inputs = {&thin, &b};
        const auto r = overlay(inputs, t, rule);
        ASSERT_EQ(r.intervalCount(), 3u);
        EXPECT_EQ(r.materialIds()[0], 2);
        EXPECT_EQ(r.tops()[0], 0.01f);
        EXPECT_EQ(r.materialIds()[1], 3);
        EXPECT_EQ(r.tops()[1], 0.0100001f);
        EXPECT_EQ(r.materialIds()[2], 1);
    }
}

TEST(OverlayTest, emptyAndAllUnknownResults) {
    Grid2D g{0, 0, 1, 1, 1, 3, ""};
    MaterialTable t = namedTable({"a"});
    const auto empty = handGrid(g, 0.0, t, {{}, {}, {}});
    const auto full = handGrid(g, 2.0, t, {{{1, 1.0f}}, {}, {{0, 1.0f}, {1, 3.0f}}});
    std::vector<const StackGrid*> inputs{&empty, &full};
    const auto none = overlay(inputs, t, [](const OverlayPiece&) { return kUnknownMaterial; });
    EXPECT_EQ(none.intervalCount(), 0u);
    EXPECT_EQ(none.zBase(), 0.0);
    const auto copy = overlay(inputs, t, [](const OverlayPiece& p) { return p.material[1]; });
    EXPECT_EQ(fieldDifference(
                  copy, handGrid(g, 0.0, t, {{{0, 2.0f}, {1, 3.0f}}, {}, {{0, 3.0f}, {1, 5.0f}}})),
              "");
    const auto both = overlay(std::vector<const StackGrid*>{&empty, &empty}, t,
                              [](const OverlayPiece&) { return MaterialId(1); });
    EXPECT_EQ(both.intervalCount(), 0u); // no piece: no input has a boundary above its base
}

TEST(OverlayTest, badInputsSayWhatIsWrong) {
    const auto a = buildStacks(randomRuns(3, 2, 5, 2, 2, 1));
    const auto b = buildStacks(randomRuns(4, 2, 5, 2, 2, 1));
    std::vector<const StackGrid*> inputs{&a, &b};
    auto keep = [](const OverlayPiece& p) { return p.material[0]; };
    try {
        overlay(inputs, a.materials(), keep);
        FAIL();
    } catch (const ValueError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("a and b are not on the same grid"), std::string::npos) << m;
        EXPECT_NE(m.find("3 x 2 cells against 4 x 2. align(b, a)"), std::string::npos) << m;
    }
    EXPECT_THROW(overlay(std::vector<const StackGrid*>{}, a.materials(), keep), ValueError);
    std::vector<const StackGrid*> one{&a};
    EXPECT_THROW(overlay(one, a.materials(), keep, {.sliverM = -1.0, .threads = 0}), ValueError);
    try {
        overlay(one, MaterialTable{}, keep);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("result table"), std::string::npos) << e.what();
    }
}

TEST(OverlayTest, theTwoInputWalkAgreesWithTheGeneralSweep) {
    // Float noise between the inputs' z_base frames and tolerances around it exercise the
    // clustering: the two-input walk must split, snap and label exactly as the n-way sweep.
    for (double shift : {0.0, 1e-7, 3e-5, 0.25, 0.2500001}) {
        const auto a = buildStacks(randomRuns(9, 7, 60, 4, 3, 11, 0.5, -10.0));
        const auto b = water(randomRuns(9, 7, 60, 2, 4, 12, 0.5, -10.0 + shift));
        const NameMap names({&a, &b});
        const StackGrid* inputs[] = {&a, &b};
        for (double sliver : {0.0, 1e-6, 1e-4, 0.3}) {
            OverlayOptions fast, general;
            fast.sliverM = general.sliverM = sliver;
            general.generalSweep = true;
            const auto x = overlay(inputs, names.table, lastKnownWins(names), fast);
            const auto y = overlay(inputs, names.table, lastKnownWins(names), general);
            EXPECT_EQ(x, y) << "shift " << shift << " sliver " << sliver;
        }
        const StackGrid* reversed[] = {&b, &a};
        const NameMap back({&b, &a});
        OverlayOptions general;
        general.generalSweep = true;
        EXPECT_EQ(overlay(reversed, back.table, lastKnownWins(back)),
                  overlay(reversed, back.table, lastKnownWins(back), general));
    }
}

TEST(OverlayTest, aMaterialsOnlyRuleIsCalledOncePerPairOfMaterials) {
    // Remembered per pair and thread: the same stacks as a call per piece, with the rule
    // called at most once per pair of materials on each thread.
    const auto a = buildStacks(randomRuns(40, 30, 60, 4, 3, 21, 0.5, -10.0));
    const auto b = water(randomRuns(40, 30, 60, 2, 4, 22, 0.5, -10.0));
    const NameMap names({&a, &b});
    const StackGrid* inputs[] = {&a, &b};
    const auto rule = lastKnownWins(names);
    std::atomic<std::size_t> calls{0};
    const OverlayRule counted = [&](const OverlayPiece& p) {
        ++calls;
        return rule(p);
    };
    for (unsigned threads : {1u, 2u}) {
        OverlayOptions perPiece, remembered;
        perPiece.threads = remembered.threads = threads;
        remembered.ruleReadsMaterialsOnly = true;
        calls = 0;
        const auto x = overlay(inputs, names.table, counted, perPiece);
        const std::size_t pieceCalls = calls.exchange(0);
        const auto y = overlay(inputs, names.table, counted, remembered);
        EXPECT_EQ(x, y) << threads << " threads";
        const std::size_t pairs = a.materials().size() * b.materials().size();
        EXPECT_LE(calls.load(), pairs * threads) << threads << " threads";
        EXPECT_GT(pieceCalls, 10 * pairs * threads) << "the case is too small to tell";
    }
    // A rule's bad id is reported as without remembering.
    OverlayOptions remembered;
    remembered.ruleReadsMaterialsOnly = true;
    EXPECT_THROW(overlay(inputs, names.table,
                         [&](const OverlayPiece&) { return MaterialId(names.table.size()); },
                         remembered),
                 ValueError);
}

namespace {
// `g` with a column `name` whose value on interval k is k * scale (distinct per interval).
StackGrid withColumn(StackGrid g, const std::string& name, float scale) {
    std::vector<float> v(g.intervalCount());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = float(k) * scale;
    g.addProperty({name, "kg/m3", std::move(v)});
    return g;
}

// The value of column `c` of `g` at height z (world metres) in cell `cell`: NaN outside the
// stack.
float valueAt(const StackGrid& g, std::size_t c, std::uint64_t cell, double z) {
    const auto st = g.stack(cell);
    double bottom = g.zBase();
    for (std::size_t k = 0; k < st.size(); ++k) {
        const double top = g.zBase() + double(st.top[k]);
        if (z > bottom && z < top) return g.properties()[c].values[g.offsets()[cell] + k];
        bottom = top;
    }
    return NAN;
}
} // namespace

TEST(OverlayTest, keptPropertiesAreEachInputsValuesOverThePiece) {
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    const auto a = handGrid(g, 0.0, namedTable({"clay"}),
                            {{{1, 1.0f, {5.0f}}, {1, 2.0f, {50.0f}}}}, {{"density", "kg/m3"}});
    const auto b = handGrid(g, 0.0, namedTable({"x"}), {{{0, 0.5f, {1.0f, 0.1f}}, {1, 3.0f, {7.0f, 0.3f}}}},
                            {{"density", "kg/m3"}, {"porosity", ""}});
    const NameMap names({&a, &b});
    const StackGrid* inputs[] = {&a, &b};
    OverlayOptions o;
    o.keepProperties = true;
    for (bool general : {false, true}) {
        o.generalSweep = general;
        const auto r = overlay(inputs, names.table, lastKnownWins(names), o);
        ASSERT_EQ(r.properties().size(), 3u);
        EXPECT_EQ(r.properties()[0].name, "a.density"); // shared names are the operand's
        EXPECT_EQ(r.properties()[1].name, "b.density");
        EXPECT_EQ(r.properties()[2].name, "porosity"); // only b has it
        EXPECT_EQ(r.properties()[0].unit, "kg/m3");
        const auto st = r.stack(0);
        ASSERT_EQ(st.size(), 4u) << "pieces equal in material stay apart where values differ";
        const std::vector<float> tops{0.5f, 1.0f, 2.0f, 3.0f};
        const std::vector<std::vector<float>> rows{
            {5.0f, 1.0f, 0.1f}, {5.0f, 7.0f, 0.3f}, {50.0f, 7.0f, 0.3f}, {NAN, 7.0f, 0.3f}};
        for (std::size_t k = 0; k < 4; ++k) {
            EXPECT_EQ(st.top[k], tops[k]);
            for (std::size_t c = 0; c < 3; ++c)
                EXPECT_TRUE(samePropertyValue(r.properties()[c].values[k], rows[k][c]))
                    << "piece " << k << " column " << c << ": " << r.properties()[c].values[k];
        }
        EXPECT_TRUE(r.isCanonical());
    }
    // Without the option the result has no columns, as before.
    EXPECT_TRUE(overlay(inputs, names.table, lastKnownWins(names)).properties().empty());
}

TEST(OverlayTest, keptPropertiesMatchTheInputsAtEveryPieceAndBothSweeps) {
    const auto a = withColumn(buildStacks(randomRuns(9, 7, 60, 4, 3, 31, 0.5, -10.0)), "density", 0.5f);
    const auto b = withColumn(buildStacks(randomRuns(9, 7, 60, 2, 4, 32, 0.5, -9.75)), "porosity", 0.01f);
    const NameMap names({&a, &b});
    const StackGrid* inputs[] = {&a, &b};
    OverlayOptions fast, general, remembered;
    fast.keepProperties = general.keepProperties = remembered.keepProperties = true;
    general.generalSweep = true;
    remembered.ruleReadsMaterialsOnly = true;
    const auto r = overlay(inputs, names.table, lastKnownWins(names), fast);
    EXPECT_EQ(r, overlay(inputs, names.table, lastKnownWins(names), general));
    EXPECT_EQ(r, overlay(inputs, names.table, lastKnownWins(names), remembered));
    ASSERT_EQ(r.properties().size(), 2u);
    EXPECT_TRUE(r.isCanonical());
    std::size_t nan = 0;
    for (std::uint64_t c = 0; c < r.cellCount(); ++c) {
        const auto st = r.stack(c);
        double bottom = r.zBase();
        for (std::size_t k = 0; k < st.size(); ++k) {
            const double top = r.zBase() + double(st.top[k]);
            const double mid = 0.5 * (bottom + top);
            const std::uint64_t at = r.offsets()[c] + k;
            EXPECT_TRUE(samePropertyValue(r.properties()[0].values[at], valueAt(a, 0, c, mid)))
                << "cell " << c << " piece " << k;
            EXPECT_TRUE(samePropertyValue(r.properties()[1].values[at], valueAt(b, 0, c, mid)))
                << "cell " << c << " piece " << k;
            nan += std::isnan(r.properties()[1].values[at]);
            bottom = top;
        }
    }
    EXPECT_GT(nan, 0u) << "the case should have pieces outside b's stacks";
    // Three inputs through the general sweep keep all three inputs' columns.
    const auto c3 = withColumn(buildStacks(randomRuns(9, 7, 60, 3, 2, 33, 0.5, -10.0)), "density", 2.0f);
    const NameMap three({&a, &b, &c3});
    const StackGrid* all[] = {&a, &b, &c3};
    const auto r3 = overlay(all, three.table, lastKnownWins(three), fast);
    ASSERT_EQ(r3.properties().size(), 3u);
    EXPECT_EQ(r3.properties()[0].name, "a.density");
    EXPECT_EQ(r3.properties()[1].name, "porosity");
    EXPECT_EQ(r3.properties()[2].name, "c.density");
}
