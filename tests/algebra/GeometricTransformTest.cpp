#include "strata/algebra/GeometricTransform.hpp"

#include "RandomStacks.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

using namespace strata;
using namespace strata::algebra;
using strata::test::randomStacks;
using strata::test::RandomStacksSpec;

namespace {

constexpr double kDzM = 0.5; // voxel height of randomStacks, metres

VoxelVolume voxels(const StackGrid& g, std::uint32_t nz) {
    VoxelSpec v;
    v.dz = kDzM;
    v.nz = nz;
    v.type = VoxelType::UInt16;
    v.nodata = 0;
    return toVoxels(g, v);
}

RandomStacksSpec richSpec(std::uint64_t nx, std::uint64_t ny, std::uint64_t seed) {
    RandomStacksSpec r;
    r.nx = std::uint32_t(nx);
    r.ny = std::uint32_t(ny);
    r.properties = true;
    r.flags = true;
    r.seed = seed;
    return r;
}

using SourceOf = std::function<std::optional<std::uint64_t>(std::uint64_t outCell)>;

/// Voxel oracle: every voxel column of `out` is the column of input cell srcOf(cell) of the
/// dense input volume (all unknown where there is none), and its stack carries the same
/// property values and flags.
void expectColumnsFrom(const StackGrid& in, const StackGrid& out, const SourceOf& srcOf) {
    const auto nz = std::uint32_t(std::ceil(std::max(in.maxTop(), out.maxTop()) / kDzM)) + 1;
    const auto vin = voxels(in, nz);
    auto expected = VoxelVolume::allocate({out.grid(), out.zBase(), kDzM, nz}, vin.type, vin.order);
    for (std::uint64_t c = 0; c < out.cellCount(); ++c) {
        const auto src = srcOf(c);
        const auto o = out.grid().cellIndex(c);
        if (!src) {
            ASSERT_EQ(out.stack(c).size(), 0u) << "cell " << c;
            continue;
        }
        const auto s = in.grid().cellIndex(*src);
        for (std::uint32_t z = 0; z < nz; ++z)
            expected.setLabel(o.i, o.j, z, vin.label(s.i, s.j, z));
        const auto a = out.stack(c), b = in.stack(*src);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t p = 0; p < in.properties().size(); ++p)
            for (std::size_t k = 0; k < a.size(); ++k)
                ASSERT_EQ(out.properties()[p].values[out.offsets()[c] + k],
                          in.properties()[p].values[in.offsets()[*src] + k]);
        if (!in.cellFlags().empty()) {
            ASSERT_EQ(out.cellFlags()[c], in.cellFlags()[*src]);
        }
    }
    EXPECT_EQ(voxels(out, nz).data, expected.data);
    EXPECT_TRUE(out.isCanonical());
    EXPECT_NO_THROW(out.validate());
}

/// (x, y) turned by q quarter turns counterclockwise about (px, py), one exact step at a time.
std::pair<double, double> turn(double x, double y, int q, double px, double py) {
    for (int k = 0; k < ((q % 4) + 4) % 4; ++k) {
        const double nx = px - (y - py), ny = py + (x - px);
        x = nx;
        y = ny;
    }
    return {x, y};
}

/// The oracle of a rigid motion: output cell c takes the input cell whose centre, moved by
/// `inverse` (output plane -> input plane), it contains.
SourceOf byCentre(const StackGrid& in, const Grid2D& out,
                  std::function<std::pair<double, double>(double, double)> inverse) {
    return [&in, out, inverse](std::uint64_t c) -> std::optional<std::uint64_t> {
        const auto ij = out.cellIndex(c);
        const auto [x, y] = inverse(out.centreX(ij.i), out.centreY(ij.j));
        const auto s = in.grid().cellAt(x, y);
        if (!s)
            return std::nullopt;
        return in.grid().cellNumber(*s);
    };
}

} // namespace

TEST(TranslateTest, movesOriginAndBaseAndKeepsEveryStack) {
    const auto in = randomStacks(richSpec(5, 3, 1));
    auto out = translate(in, 250.0, -1000.0, 12.5);
    EXPECT_EQ(out.grid().x0, in.grid().x0 + 250.0);
    EXPECT_EQ(out.grid().y0, in.grid().y0 - 1000.0);
    EXPECT_EQ(out.zBase(), in.zBase() + 12.5);
    EXPECT_EQ(out.grid().nx, 5u);
    expectColumnsFrom(in, out, byCentre(in, out.grid(), [](double x, double y) {
                          return std::pair{x - 250.0, y + 1000.0};
                      }));
    // The world height of every interval moves by dz.
    const Point3 p{in.grid().centreX(2), in.grid().centreY(1), in.zBase() + 1.2};
    EXPECT_EQ(out.sample({p.x + 250.0, p.y - 1000.0, p.z + 12.5}), in.sample(p));
    EXPECT_EQ(translate(out, -250.0, 1000.0, -12.5), in);
    EXPECT_THROW(translate(in, NAN, 0.0, 0.0), ValueError);
    EXPECT_THROW(translate(in, 0.0, 0.0, INFINITY), ValueError);
}

TEST(RotateTest, quarterTurnsMatchTheVoxelOracleForBothPivots) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
        for (auto pivot : {RotationPivot::GridCentre, RotationPivot::SrsOrigin})
            for (int q : {-1, 0, 1, 2, 3, 5}) {
                const auto in = randomStacks(richSpec(2 + seed % 4, 1 + seed % 3, seed));
                const auto& g = in.grid();
                const double px = pivot == RotationPivot::GridCentre ? g.x0 + g.nx * g.dx / 2 : 0.0;
                const double py = pivot == RotationPivot::GridCentre ? g.y0 + g.ny * g.dy / 2 : 0.0;
                SCOPED_TRACE("seed " + std::to_string(seed) + " turns " + std::to_string(q));
                auto out = rotate90(in, q, pivot);
                const bool odd = (q % 2) != 0;
                EXPECT_EQ(out.grid().nx, odd ? g.ny : g.nx);
                EXPECT_EQ(out.grid().dx, odd ? g.dy : g.dx);
                // Every input cell centre, turned forward, lies in the output grid ...
                for (std::uint32_t j = 0; j < g.ny; ++j)
                    for (std::uint32_t i = 0; i < g.nx; ++i) {
                        const auto [x, y] = turn(g.centreX(i), g.centreY(j), q, px, py);
                        EXPECT_TRUE(out.grid().cellAt(x, y)) << i << ", " << j;
                    }
                // ... and every output cell holds the stack its centre comes from.
                expectColumnsFrom(in, out, byCentre(in, out.grid(), [=](double x, double y) {
                                      return turn(x, y, -q, px, py);
                                  }));
                if (pivot == RotationPivot::GridCentre) {
                    EXPECT_DOUBLE_EQ(out.grid().x0 + out.grid().nx * out.grid().dx / 2, px);
                    EXPECT_DOUBLE_EQ(out.grid().y0 + out.grid().ny * out.grid().dy / 2, py);
                }
            }
}

TEST(RotateTest, compositionsAreExact) {
    const auto in = randomStacks(richSpec(5, 3, 7));
    for (auto pivot : {RotationPivot::GridCentre, RotationPivot::SrsOrigin}) {
        auto r = in;
        for (int k = 0; k < 4; ++k)
            r = rotate90(r, 1, pivot);
        EXPECT_EQ(r, in);
        EXPECT_EQ(rotate90(rotate90(in, 1, pivot), -1, pivot), in);
        EXPECT_EQ(rotate90(rotate90(in, 1, pivot), 1, pivot), rotate90(in, 2, pivot));
        EXPECT_EQ(rotate90(in, 4, pivot), in);
    }
    EXPECT_EQ(mirror(mirror(in, MirrorAxis::Y), MirrorAxis::X), rotate90(in, 2));
}

TEST(RotateTest, awkwardCoordinatesComeBackWithinRounding) {
    auto r = richSpec(4, 7, 3);
    r.grid = Grid2D{123456.789, 456789.123, 0.3, 1.7, 4, 7, "EPSG:32631"};
    const auto in = randomStacks(r);
    auto back = in;
    for (int k = 0; k < 4; ++k)
        back = rotate90(back, 1);
    EXPECT_NEAR(back.grid().x0, in.grid().x0, 1e-9);
    EXPECT_NEAR(back.grid().y0, in.grid().y0, 1e-9);
    EXPECT_EQ(back.grid().dx, in.grid().dx);
    EXPECT_EQ(back.grid().nx, in.grid().nx);
    EXPECT_TRUE(
        std::equal(back.tops().begin(), back.tops().end(), in.tops().begin(), in.tops().end()));
    EXPECT_EQ(back.properties(), in.properties());
}

TEST(RotateTest, oneCellOneRowAndEmptyModels) {
    const auto one = randomStacks(richSpec(1, 1, 2));
    auto turned = rotate90(one, 1, RotationPivot::GridCentre);
    EXPECT_TRUE(std::ranges::equal(turned.tops(), one.tops()));
    EXPECT_EQ(turned.grid().dx, one.grid().dy); // 10 x 20 m becomes 20 x 10 m
    EXPECT_EQ(rotate90(turned, -1, RotationPivot::GridCentre), one);
    const auto row = randomStacks(richSpec(6, 1, 4));
    auto col = rotate90(row, 1);
    EXPECT_EQ(col.grid().nx, 1u);
    EXPECT_EQ(col.grid().ny, 6u);
    for (std::uint32_t j = 0; j < 6; ++j)
        EXPECT_TRUE(
            std::ranges::equal(col.stack(CellIndex{0, j}).top, row.stack(CellIndex{j, 0}).top));
    StackBuildSpec spec;
    spec.grid = {0.0, 4.0, 2.0, 1.0, 3, 2, ""};
    const auto empty = buildStackGrid(spec, [](std::uint64_t, StackSink&) {});
    auto e = rotate90(empty, 3, RotationPivot::SrsOrigin);
    EXPECT_EQ(e.intervalCount(), 0u);
    EXPECT_EQ(e.grid().nx, 2u);
    EXPECT_EQ(e.grid().x0, 4.0); // (x, y) -> (y, -x) about (0, 0)
    EXPECT_EQ(e.grid().y0, -6.0);
    EXPECT_EQ(mirror(empty, MirrorAxis::X), empty);
}

TEST(MirrorTest, matchesTheVoxelOracleAndTwiceIsIdentity) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const auto in = randomStacks(richSpec(1 + seed, 4 - seed % 3, seed));
        const auto& g = in.grid();
        const double cx = g.x0 + g.nx * g.dx / 2, cy = g.y0 + g.ny * g.dy / 2;
        auto mx = mirror(in, MirrorAxis::X);
        EXPECT_EQ(mx.grid(), g);
        expectColumnsFrom(in, mx, byCentre(in, g, [=](double x, double y) {
                              return std::pair{2 * cx - x, y};
                          }));
        auto my = mirror(in, MirrorAxis::Y);
        expectColumnsFrom(in, my, byCentre(in, g, [=](double x, double y) {
                              return std::pair{x, 2 * cy - y};
                          }));
        EXPECT_EQ(mirror(mx, MirrorAxis::X), in);
        EXPECT_EQ(mirror(my, MirrorAxis::Y), in);
    }
}

namespace {

/// A UTM 31N model of `nx` x `ny` cells of 100 m, in the Netherlands (about 4.5 E, 52.4 N).
StackGrid utm31Model(std::uint32_t nx, std::uint32_t ny, std::uint64_t seed) {
    auto r = richSpec(nx, ny, seed);
    r.grid = Grid2D{600000.0, 5800000.0, 100.0, 100.0, nx, ny, "EPSG:32631"};
    return randomStacks(r);
}

/// The oracle of a conversion: output cell centre, converted back with srs::convert (grid x,
/// y given in each CRS's own axis order), then the input cell containing it.
SourceOf nearestThroughSrs(const StackGrid& in, const Grid2D& out, bool outLatFirst,
                           bool inLatFirst = false) {
    const auto from = srs::Srs::parse(out.srs), to = srs::Srs::parse(in.grid().srs);
    return byCentre(in, out, [=](double x, double y) {
        const auto p =
            srs::convert(from, to, outLatFirst ? srs::Coord3{y, x, 0} : srs::Coord3{x, y, 0});
        return inLatFirst ? std::pair{p.y, p.x} : std::pair{p.x, p.y};
    });
}

} // namespace

TEST(ReprojectTest, utm31ToUtm32TakesTheNearestStackAndKeepsCellArea) {
    const auto in = utm31Model(23, 17, 1);
    auto out = reproject(in, srs::Srs::epsg(32632));
    EXPECT_EQ(out.grid().srs, "EPSG:32632");
    EXPECT_EQ(out.zBase(), in.zBase());
    // Conformal projections: the cell area is about the input's (scale factors differ by
    // well under 1 % here).
    EXPECT_NEAR(out.grid().dx * out.grid().dy / (100.0 * 100.0), 1.0, 0.01);
    EXPECT_EQ(out.grid().dx, out.grid().dy);
    expectColumnsFrom(in, out, nearestThroughSrs(in, out.grid(), false));
    // The output covers the input: every input centre lands inside it, and the grid's
    // rotation between zones leaves empty corners.
    const auto t = srs::Transform(srs::Srs::epsg(32631), srs::Srs::epsg(32632));
    for (std::uint32_t j = 0; j < 17; ++j)
        for (std::uint32_t i = 0; i < 23; ++i) {
            const auto p = t.apply({in.grid().centreX(i), in.grid().centreY(j), 0});
            EXPECT_TRUE(out.grid().cellAt(p.x, p.y));
        }
    EXPECT_EQ(out.stack(0).size(), 0u);
}

TEST(ReprojectTest, givenCellSizeAndLatitudeFirstTarget) {
    const auto in = utm31Model(8, 6, 2);
    auto out = reproject(in, srs::Srs::epsg(4326), {0.0004, 0});
    EXPECT_EQ(out.grid().dx, 0.0004);
    EXPECT_NEAR(out.grid().x0, 4.46, 0.05); // grid x is longitude even though 4326 is lat-first
    EXPECT_NEAR(out.grid().y0, 52.33, 0.05);
    expectColumnsFrom(in, out, nearestThroughSrs(in, out.grid(), true));
    // And back to UTM at 50 m: a finer grid that again matches the oracle.
    auto back = reproject(out, srs::Srs::epsg(32631), {50.0, 0});
    expectColumnsFrom(out, back, nearestThroughSrs(out, back.grid(), false, true));
}

TEST(ReprojectTest, sameSrsIsACopyOrAResampling) {
    const auto in = utm31Model(5, 4, 3);
    EXPECT_EQ(reproject(in, srs::Srs::epsg(32631)), in);
    auto fine = reproject(in, srs::Srs::epsg(32631), {25.0, 0});
    EXPECT_EQ(fine.grid().nx, 20u);
    EXPECT_EQ(fine.grid().x0, in.grid().x0);
    expectColumnsFrom(in, fine, nearestThroughSrs(in, fine.grid(), false));
}

TEST(ReprojectTest, oneCellAndOneRowModels) {
    const auto one = utm31Model(1, 1, 4);
    auto out = reproject(one, srs::Srs::epsg(32632));
    EXPECT_GE(out.cellCount(), 1u);
    expectColumnsFrom(one, out, nearestThroughSrs(one, out.grid(), false));
    const auto row = utm31Model(12, 1, 5);
    auto r = reproject(row, srs::Srs::epsg(32632), {30.0, 0});
    expectColumnsFrom(row, r, nearestThroughSrs(row, r.grid(), false));
}

TEST(ReprojectTest, allUnknownModelGivesEmptyStacks) {
    StackBuildSpec spec;
    spec.grid = {600000.0, 5800000.0, 100.0, 100.0, 4, 3, "EPSG:32631"};
    const auto empty = buildStackGrid(spec, [](std::uint64_t, StackSink&) {});
    auto out = reproject(empty, srs::Srs::epsg(32632));
    EXPECT_GE(out.cellCount(), 12u);
    EXPECT_EQ(out.intervalCount(), 0u);
}

TEST(ReprojectTest, refusesWhatItCannotConvert) {
    auto in = utm31Model(3, 3, 6);
    EXPECT_THROW(reproject(in, srs::Srs::epsg(4978)), UnsupportedError);  // geocentric
    EXPECT_THROW(reproject(in, srs::Srs::epsg(27700)), UnsupportedError); // OSGB36: datum
    EXPECT_THROW(reproject(in, srs::Srs::utm(10, true)), ValueError);     // far outside zone 10
    EXPECT_THROW(reproject(in, srs::Srs::epsg(32632), {0.0, 0}), ValueError);
    EXPECT_THROW(reproject(in, srs::Srs::epsg(32632), {NAN, 0}), ValueError);
    EXPECT_THROW(reproject(in, srs::Srs::epsg(32632), {1e-6, 0}), ValueError); // 2^32 cells
    auto r = richSpec(3, 3, 6);
    r.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 3, 3, ""};
    EXPECT_THROW(reproject(randomStacks(r), srs::Srs::epsg(32632)), ValueError); // no SRS
    r.grid->srs = "EPSG:27700";
    try {
        reproject(randomStacks(r), srs::Srs::epsg(32631));
        FAIL() << "OSGB36 is not convertible";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("EPSG:27700"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("UTM"), std::string::npos) << e.what();
    }
}

TEST(ReprojectTest, sameBytesForAnyThreadCount) {
    const auto in = utm31Model(60, 40, 8);
    EXPECT_EQ(reproject(in, srs::Srs::epsg(32632), {20.0, 1}),
              reproject(in, srs::Srs::epsg(32632), {20.0, 2}));
}
