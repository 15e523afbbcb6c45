#include "strata/algebra/Zonal.hpp"

#include "algebra/OracleSupport.hpp"
#include "support/SyntheticModel.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Voxel counts of one zone.
struct Counts {
    std::uint64_t total = 0, known = 0, material = 0;
};

/// The oracle for stack zones: both models as voxels of height dz on one vertical lattice
/// (their z_bases differ by whole voxels), counted voxel by voxel.
std::vector<Counts> countStackZones(const StackGrid& model, MaterialId material,
                                    const StackGrid& zones, double dz) {
    auto mv = voxelIds(model, dz);
    auto zv = voxelIds(zones, dz);
    const double base = std::min(model.zBase(), zones.zBase());
    const auto mOff = std::int64_t(std::llround((model.zBase() - base) / dz));
    const auto zOff = std::int64_t(std::llround((zones.zBase() - base) / dz));
    const std::int64_t layers = std::max(mOff + mv.nz, zOff + zv.nz);
    std::vector<Counts> counts(zones.materials().size());
    for (std::uint32_t j = 0; j < mv.ny; ++j)
        for (std::uint32_t i = 0; i < mv.nx; ++i)
            for (std::int64_t l = 0; l < layers; ++l) {
                const MaterialId z = zv.at(i, j, l - zOff);
                if (z == kUnknownMaterial)
                    continue;
                const MaterialId m = mv.at(i, j, l - mOff);
                ++counts[z].total;
                if (m != kUnknownMaterial)
                    ++counts[z].known;
                if (m == material)
                    ++counts[z].material;
            }
    return counts;
}

double percentOf(const Counts& c) {
    return c.known ? 100.0 * double(c.material) / double(c.known) : kNaN;
}

const PropertyColumn& column(const StackGrid& g, const std::string& name) {
    for (const auto& p : g.properties())
        if (p.name == name)
            return p;
    throw std::runtime_error("no column " + name);
}

/// Compares a stack-zone result with the voxel oracle: table rows and the percent column.
void expectMatchesOracle(const ZonalResult& r, const StackGrid& model, MaterialId material,
                         const StackGrid& zones, double dz) {
    auto counts = countStackZones(model, material, zones, dz);
    const double area = model.grid().dx * model.grid().dy;
    std::size_t row = 0;
    for (std::size_t z = 1; z < counts.size(); ++z) {
        if (!counts[z].total)
            continue;
        ASSERT_LT(row, r.table.rows.size());
        const auto& got = r.table.rows[row++];
        SCOPED_TRACE("zone " + got.zone);
        EXPECT_EQ(got.zone, zones.materials().at(MaterialId(z)).name);
        EXPECT_EQ(got.code, zones.materials().at(MaterialId(z)).code);
        // dz is a power of two and heights are whole voxels: the sums are exact.
        const double want = percentOf(counts[z]);
        if (std::isnan(want))
            EXPECT_TRUE(std::isnan(got.percent));
        else
            EXPECT_EQ(got.percent, want);
        EXPECT_EQ(got.volumeM3, double(counts[z].material) * dz * area);
        EXPECT_EQ(got.zoneVolumeM3, double(counts[z].total) * dz * area);
    }
    EXPECT_EQ(row, r.table.rows.size());
    // The field: the zone stacks unchanged, each interval carrying its zone's percentage.
    ASSERT_EQ(r.field.intervalCount(), zones.intervalCount());
    EXPECT_TRUE(std::equal(zones.tops().begin(), zones.tops().end(), r.field.tops().begin()));
    const auto& pc = column(r.field, "percent");
    EXPECT_EQ(pc.unit, "%");
    for (std::uint64_t k = 0; k < r.field.intervalCount(); ++k) {
        const MaterialId z = r.field.materialIds()[k];
        ASSERT_EQ(z, zones.materialIds()[k]);
        const float want = z ? float(percentOf(counts[z])) : float(kNaN);
        if (std::isnan(want))
            EXPECT_TRUE(std::isnan(pc.values[k])) << k;
        else
            EXPECT_EQ(pc.values[k], want) << k;
    }
    EXPECT_NO_THROW(r.field.validate());
    EXPECT_TRUE(r.field.isCanonical());
}

} // namespace

TEST(ZonalTest, stackZonesMatchTheVoxelOracleOnSyntheticModels) {
    LayeredSpec ms;
    ms.nx = 9, ms.ny = 7, ms.nz = 40, ms.nodata = 0, ms.seed = 3;
    auto model = buildStacks(makeLayeredVolume(ms));
    LayeredSpec zs = ms;
    zs.nz = 30, zs.zBase = ms.zBase + 4 * ms.dz, zs.layers = 4, zs.lenses = 0, zs.seed = 7;
    zs.palette = {11, 12, 13, 14};
    auto zones = buildStacks(makeLayeredVolume(zs));
    for (MaterialId m = 1; m < model.materials().size(); ++m) {
        SCOPED_TRACE("material " + model.materials().at(m).name);
        expectMatchesOracle(zonalPercentage(model, m, zones), model, m, zones, ms.dz);
    }
}

TEST(ZonalTest, stackZonesMatchTheVoxelOracleExhaustivelyOnRandomColumns) {
    // Random labels with unknown voxels inside the stacks; zones below, above and across the
    // model; thousands of intervals per stack in the tall case.
    struct Case {
        std::uint32_t nx, ny, mz, zz;
        double zoneShiftVoxels;
        std::uint64_t seed;
    };
    for (const Case& c :
         {Case{1, 1, 12, 9, 3, 1}, Case{1, 6, 10, 14, -5, 2}, Case{5, 1, 8, 8, 0, 3},
          Case{4, 3, 20, 6, 18, 4}, Case{2, 2, 6000, 5000, -700, 5}}) {
        SCOPED_TRACE("case seed " + std::to_string(c.seed));
        const double dz = 0.25;
        auto grid = gridOf(c.nx, c.ny, 3.0, 5.0, 1000.0, 2000.0);
        auto model = buildStacks(randomVolume(grid, -10.0, dz, c.mz, 4, c.seed));
        auto zones = buildStacks(
            randomVolume(grid, -10.0 + c.zoneShiftVoxels * dz, dz, c.zz, 3, c.seed + 100));
        for (MaterialId m = 1; m < model.materials().size(); ++m)
            expectMatchesOracle(zonalPercentage(model, m, zones), model, m, zones, dz);
    }
}

TEST(ZonalTest, rasterZonesMatchTheVoxelOracle) {
    LayeredSpec ms;
    ms.nx = 11, ms.ny = 6, ms.nz = 36, ms.nodata = 0, ms.seed = 9, ms.dx = 25, ms.dy = 40;
    auto model = buildStacks(makeLayeredVolume(ms));
    field::ScalarRaster zones{model.grid(), "zone", "", {}};
    for (std::uint32_t j = 0; j < ms.ny; ++j)
        for (std::uint32_t i = 0; i < ms.nx; ++i)
            zones.values.push_back((i + j) % 5 == 0 ? kNaN : double((i * 7 + j * 3) % 4) - 1.5);
    auto vox = voxelIds(model, ms.dz);
    const MaterialId sand = 2;
    std::map<double, Counts> counts;
    for (std::uint32_t j = 0; j < ms.ny; ++j)
        for (std::uint32_t i = 0; i < ms.nx; ++i) {
            const double z = zones.at(i, j);
            if (std::isnan(z))
                continue;
            auto& c = counts[z];
            std::uint64_t highest = 0;
            for (std::uint32_t k = 0; k < vox.nz; ++k) {
                const MaterialId m = vox.at(i, j, k);
                if (m != kUnknownMaterial)
                    highest = k + 1, ++c.known;
                if (m == sand)
                    ++c.material;
            }
            c.total += highest; // the zone is the stack: z_base up to its last top
        }
    auto r = zonalPercentage(model, sand, zones);
    ASSERT_EQ(r.table.rows.size(), counts.size());
    EXPECT_EQ(r.table.material, model.materials().at(sand).name);
    const double area = ms.dx * ms.dy;
    std::size_t row = 0;
    for (const auto& [z, c] : counts) {
        const auto& got = r.table.rows[row++];
        EXPECT_EQ(got.zone, shortestDecimal(z));
        EXPECT_EQ(got.code, "");
        EXPECT_EQ(got.percent, percentOf(c));
        EXPECT_EQ(got.volumeM3, double(c.material) * ms.dz * area);
        EXPECT_EQ(got.zoneVolumeM3, double(c.total) * ms.dz * area);
    }
    // The field is the model with the zone's percentage on every interval of a zoned cell.
    ASSERT_EQ(r.field.intervalCount(), model.intervalCount());
    EXPECT_TRUE(std::equal(model.materialIds().begin(), model.materialIds().end(),
                           r.field.materialIds().begin()));
    const auto& pc = column(r.field, "percent");
    for (std::uint64_t cell = 0; cell < model.cellCount(); ++cell) {
        const double z = zones.values[cell];
        for (auto k = model.offsets()[cell]; k < model.offsets()[cell + 1]; ++k)
            if (std::isnan(z))
                EXPECT_TRUE(std::isnan(pc.values[k]));
            else
                EXPECT_EQ(pc.values[k], float(percentOf(counts[z])));
    }
}

TEST(ZonalTest, resultsDoNotDependOnTheThreadCount) {
    // More cells than one summation block, so threads share the work.
    LayeredSpec ms;
    ms.nx = 50, ms.ny = 45, ms.nz = 12, ms.nodata = 0, ms.seed = 11, ms.dz = 0.3;
    auto model = buildStacks(makeLayeredVolume(ms));
    LayeredSpec zs = ms;
    zs.layers = 3, zs.lenses = 0, zs.seed = 12, zs.zBase = ms.zBase + 0.1;
    zs.palette = {21, 22, 23};
    auto zones = buildStacks(makeLayeredVolume(zs));
    field::ScalarRaster raster{model.grid(), "zone", "", {}};
    for (std::uint64_t c = 0; c < model.cellCount(); ++c)
        raster.values.push_back(double(c % 7));
    for (MaterialId m : {MaterialId(1), MaterialId(3)}) {
        auto one = zonalPercentage(model, m, zones, {1});
        auto two = zonalPercentage(model, m, zones, {2});
        auto three = zonalPercentage(model, m, zones, {3});
        EXPECT_EQ(one.table, two.table);
        EXPECT_EQ(one.table, three.table);
        EXPECT_TRUE(
            sameBits(column(one.field, "percent").values, column(two.field, "percent").values));
        EXPECT_TRUE(
            sameBits(column(one.field, "percent").values, column(three.field, "percent").values));
        auto r1 = zonalPercentage(model, m, raster, {1});
        auto r2 = zonalPercentage(model, m, raster, {2});
        EXPECT_EQ(r1.table, r2.table);
        EXPECT_EQ(r1.field, r2.field);
    }
}

TEST(ZonalTest, differentZBasesAreComparedInWorldHeights) {
    // 1 x 1: model on z_base 0: sand (0, 2], clay (2, 3], sand (3, 5]; zones on z_base 1:
    // A (1, 3], B (3, 6] world. A holds 1 m sand and 1 m clay; B 2 m sand and 1 m unknown.
    auto mats = tableOf({"sand", "clay"});
    auto model = stacksOf(gridOf(1, 1, 2.0, 3.0), 0.0, mats, {{{1, 2.0f}, {2, 3.0f}, {1, 5.0f}}});
    auto units = tableOf({"A", "B", "C"});
    auto zones = stacksOf(gridOf(1, 1, 2.0, 3.0), 1.0, units, {{{1, 2.0f}, {2, 5.0f}}});
    auto r = zonalPercentage(model, 1, zones);
    ASSERT_EQ(r.table.rows.size(), 2u); // C has no volume: no row
    EXPECT_EQ(r.table.rows[0], (field::ZoneRow{"A", "A", 50.0, 6.0, 12.0}));
    EXPECT_EQ(r.table.rows[1], (field::ZoneRow{"B", "B", 100.0, 12.0, 18.0}));
    EXPECT_EQ(column(r.field, "percent").values, (std::vector<float>{50.0f, 100.0f}));
}

TEST(ZonalTest, aZoneWithoutKnownModelHasNoPercentage) {
    // Zone B lies wholly above the model: it has volume, but none of it is known.
    auto mats = tableOf({"sand"});
    auto model = stacksOf(gridOf(1, 1), 0.0, mats, {{{1, 1.0f}}});
    auto units = tableOf({"A", "B"});
    auto zones = stacksOf(gridOf(1, 1), 0.0, units, {{{1, 1.0f}, {0, 2.0f}, {2, 4.0f}}});
    auto r = zonalPercentage(model, 1, zones);
    ASSERT_EQ(r.table.rows.size(), 2u);
    EXPECT_EQ(r.table.rows[0].percent, 100.0);
    EXPECT_TRUE(std::isnan(r.table.rows[1].percent));
    EXPECT_EQ(r.table.rows[1].volumeM3, 0.0);
    EXPECT_EQ(r.table.rows[1].zoneVolumeM3, 2.0);
    const auto& pc = column(r.field, "percent").values;
    ASSERT_EQ(pc.size(), 3u);
    EXPECT_EQ(pc[0], 100.0f);
    EXPECT_TRUE(std::isnan(pc[1])); // no zone
    EXPECT_TRUE(std::isnan(pc[2])); // no known volume
}

TEST(ZonalTest, aMaterialThatNeverOccursHasZeroPercent) {
    auto mats = tableOf({"sand", "peat"});
    auto model = stacksOf(gridOf(3, 1), 0.0, mats, {{{1, 1.0f}}, {{1, 2.0f}}, {}});
    field::ScalarRaster zones{gridOf(3, 1), "zone", "", {4.0, 4.0, 5.0}};
    auto r = zonalPercentage(model, 2, zones);
    ASSERT_EQ(r.table.rows.size(), 1u); // zone 5 is an empty stack: no volume, no row
    EXPECT_EQ(r.table.rows[0], (field::ZoneRow{"4", "", 0.0, 0.0, 3.0}));
}

TEST(ZonalTest, emptyAndAllUnknownZonesGiveAnEmptyTable) {
    auto mats = tableOf({"sand"});
    auto model = stacksOf(gridOf(1, 4), 0.0, mats, {{{1, 1.0f}}, {{1, 1.0f}}, {{1, 1.0f}}, {}});
    field::ScalarRaster none{gridOf(1, 4), "zone", "", {kNaN, kNaN, kNaN, kNaN}};
    auto r = zonalPercentage(model, 1, none);
    EXPECT_TRUE(r.table.rows.empty());
    for (float v : column(r.field, "percent").values)
        EXPECT_TRUE(std::isnan(v));
    auto noZones = stacksOf(gridOf(1, 4), 0.0, tableOf({"A"}), {{}, {}, {}, {}});
    auto s = zonalPercentage(model, 1, noZones);
    EXPECT_TRUE(s.table.rows.empty());
    EXPECT_EQ(s.field.intervalCount(), 0u);
}

TEST(ZonalTest, hairThinIntervalsCountTheirThickness) {
    const float thin = 1e-7f;
    auto mats = tableOf({"sand", "clay"});
    auto model = stacksOf(gridOf(1, 1), 0.0, mats, {{{1, thin}, {2, 1.0f}}});
    auto units = tableOf({"A", "B"});
    auto zones = stacksOf(gridOf(1, 1), 0.0, units, {{{1, thin}, {2, 1.0f}}});
    auto r = zonalPercentage(model, 1, zones);
    ASSERT_EQ(r.table.rows.size(), 2u);
    EXPECT_EQ(r.table.rows[0].percent, 100.0);
    EXPECT_EQ(r.table.rows[0].zoneVolumeM3, double(thin));
    EXPECT_EQ(r.table.rows[1].percent, 0.0);
    auto whole = stacksOf(gridOf(1, 1), 0.0, units, {{{1, 1.0f}}});
    EXPECT_EQ(zonalPercentage(model, 1, whole).table.rows[0].percent, 100.0 * double(thin));
}

TEST(ZonalTest, thousandsOfIntervalsSumExactly) {
    // 4000 alternating 0.25 m intervals of sand and clay under one 1000 m zone, and under
    // 2000 alternating 0.5 m zones: every zone is half sand.
    StackList column4000, zones2000;
    for (int k = 1; k <= 4000; ++k)
        column4000.push_back({MaterialId(1 + k % 2), 0.25f * float(k)});
    for (int k = 1; k <= 2000; ++k)
        zones2000.push_back({MaterialId(1 + k % 2), 0.5f * float(k)});
    auto model = stacksOf(gridOf(1, 1), 0.0, tableOf({"sand", "clay"}), {column4000});
    auto one = stacksOf(gridOf(1, 1), 0.0, tableOf({"A"}), {{{1, 1000.0f}}});
    EXPECT_EQ(zonalPercentage(model, 1, one).table.rows.at(0).percent, 50.0);
    auto r =
        zonalPercentage(model, 1, stacksOf(gridOf(1, 1), 0.0, tableOf({"A", "B"}), {zones2000}));
    ASSERT_EQ(r.table.rows.size(), 2u);
    EXPECT_EQ(r.table.rows[0].percent, 50.0);
    EXPECT_EQ(r.table.rows[1].percent, 50.0);
    EXPECT_EQ(r.table.rows[0].zoneVolumeM3, 500.0);
}

TEST(ZonalTest, otherColumnsAreKeptAndPercentReplaced) {
    auto mats = tableOf({"sand", "clay"});
    auto model = stacksOf(gridOf(2, 1), 0.0, mats, {{{1, 1.0f}, {2, 3.0f}}, {{2, 2.0f}}});
    model.addProperty({"density", "kg/m3", {1800.0f, 1600.0f, 1650.0f}});
    model.addProperty({"percent", "%", {1.0f, 2.0f, 3.0f}});
    model.setCellFlags({kCellFlagBorehole, 0});
    field::ScalarRaster zones{gridOf(2, 1), "zone", "", {1.0, 1.0}};
    auto r = zonalPercentage(model, 1, zones);
    ASSERT_EQ(r.field.properties().size(), 2u);
    EXPECT_EQ(r.field.properties()[0], model.properties()[0]);
    EXPECT_EQ(r.field.properties()[1].name, "percent");
    const float p = float(100.0 / 5.0);
    EXPECT_EQ(r.field.properties()[1].values, (std::vector<float>{p, p, p}));
    EXPECT_EQ(std::vector<std::uint8_t>(r.field.cellFlags().begin(), r.field.cellFlags().end()),
              (std::vector<std::uint8_t>{kCellFlagBorehole, 0}));
}

TEST(ZonalTest, badRequestsAreRefusedWithClearErrors) {
    auto mats = tableOf({"sand"});
    auto model = stacksOf(gridOf(2, 2), 0.0, mats, {{{1, 1.0f}}, {}, {}, {}});
    auto units = tableOf({"A"});
    auto expectError = [](auto&& call, const std::string& part) {
        try {
            call();
            ADD_FAILURE() << "no error; wanted one saying " << part;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    auto narrower = stacksOf(gridOf(1, 2), 0.0, units, {{}, {}});
    expectError([&] { zonalPercentage(model, 1, narrower); }, "model and zones are not on the same grid");
    auto shifted = stacksOf(gridOf(2, 2, 1.0, 1.0, 0.5), 0.0, units, {{}, {}, {}, {}});
    expectError([&] { zonalPercentage(model, 1, shifted); }, "resample");
    auto other = gridOf(2, 2);
    other.srs = "EPSG:28992";
    expectError(
        [&] {
            auto g = gridOf(2, 2);
            g.srs = "EPSG:7415";
            auto a = stacksOf(g, 0.0, mats, {{}, {}, {}, {}});
            zonalPercentage(a, 1, stacksOf(other, 0.0, units, {{}, {}, {}, {}}));
        },
        "SRS");
    expectError([&] { zonalPercentage(model, 0, narrower); }, "unknown material");
    expectError([&] { zonalPercentage(model, 7, narrower); }, "material id 7");
    field::ScalarRaster short3{gridOf(2, 2), "zone", "", {1.0, 2.0, 3.0}};
    expectError([&] { zonalPercentage(model, 1, short3); }, "3 values for 4 cells");
    field::ScalarRaster inf{
        gridOf(2, 2), "zone", "", {1.0, 2.0, std::numeric_limits<double>::infinity(), 3.0}};
    expectError([&] { zonalPercentage(model, 1, inf); }, "cell (0, 1)");
    auto geo = gridOf(2, 2);
    geo.srs = "EPSG:4326";
    auto inDegrees = stacksOf(geo, 0.0, mats, {{{1, 1.0f}}, {}, {}, {}});
    field::ScalarRaster z4{geo, "zone", "", {1.0, 1.0, 1.0, 1.0}};
    EXPECT_THROW(zonalPercentage(inDegrees, 1, z4), UnsupportedError);
}
