// Reading voxel NetCDF files written through the netCDF C API in GeoTOP's and CF's layouts.

#include "io/voxel/VoxelTestFiles.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

using test::NcLayout;

/// A small GeoTOP-like block: byte lithoklasse labels, -127 above ground.
VoxelVolume geotopBlock(VoxelOrder order = VoxelOrder::ZFastest) {
    test::LayeredSpec s;
    s.nx = 13, s.ny = 9, s.nz = 37;
    s.x0 = 155000.0, s.y0 = 463000.0, s.dx = 100.0, s.dy = 100.0, s.zBase = -50.0, s.dz = 0.5;
    s.type = VoxelType::Int8;
    s.order = order;
    s.nodata = -127;
    s.palette = {1, 2, 3, 5, 6, 7, 8, 9};
    return test::makeLayeredVolume(s);
}

NcLayout geotopLayout() {
    NcLayout l;
    l.dims = "xyz";
    l.coordText = {{"epsg", "7415"}};
    return l;
}

TEST(VoxelNetcdfRead, GeotopLayoutEveryVoxelAndLegendCsv) {
    test::TempDir dir("voxel_geotop");
    auto v = geotopBlock();
    test::writeTestNetcdf(dir / "geotop.nc", v, geotopLayout());
    test::writeGeotopLegendCsv(dir / "legend.csv");
    VoxelNetcdfReadOptions o;
    o.legendCsv = dir / "legend.csv";
    auto r = readVoxelNetcdf(dir / "geotop.nc", o);
    EXPECT_EQ(r.order, VoxelOrder::ZFastest); // the file's fastest dimension is z
    test::expectSameVoxels(v, r);
    EXPECT_EQ(r.nodata, std::optional<std::int64_t>(-127));
    EXPECT_EQ(r.geometry.grid.srs, "EPSG:7415");
    EXPECT_DOUBLE_EQ(r.geometry.grid.x0, 155000.0);
    EXPECT_DOUBLE_EQ(r.geometry.zBase, -50.0);
    EXPECT_EQ(r.legend, test::geotopLithoklasseLegend());
}

TEST(VoxelNetcdfRead, GeotopLayoutWithDescendingYAndNumericEpsg) {
    test::TempDir dir("voxel_geotop_ydown");
    auto v = geotopBlock();
    auto l = geotopLayout();
    l.coordText.clear();
    l.coordEpsgNumber = 7415;
    l.descending = {false, true, false};
    test::writeTestNetcdf(dir / "geotop.nc", v, l);
    auto r = readVoxelNetcdf(dir / "geotop.nc");
    test::expectSameVoxels(v, r);
    EXPECT_EQ(r.geometry.grid.srs, "EPSG:7415");
    EXPECT_DOUBLE_EQ(r.geometry.grid.y0, 463000.0);
    EXPECT_TRUE(r.legend.empty());
}

TEST(VoxelNetcdfRead, ZyxLayoutWithFlagsAndWktCrs) {
    test::TempDir dir("voxel_zyx");
    auto v = geotopBlock(VoxelOrder::XFastest);
    v.legend = test::geotopLithoklasseLegend();
    for (auto& [code, m] : v.legend)
        m.colour.reset();
    NcLayout l;
    l.flags = true;
    l.crsWkt = "PROJCS[\"Amersfoort / RD New\",GEOGCS[\"Amersfoort\",AUTHORITY[\"EPSG\",\"4289\"]],"
               "AUTHORITY[\"EPSG\",\"28992\"]]";
    test::writeTestNetcdf(dir / "zyx.nc", v, l);
    auto r = readVoxelNetcdf(dir / "zyx.nc");
    EXPECT_EQ(r.order, VoxelOrder::XFastest);
    test::expectSameVoxels(v, r);
    EXPECT_EQ(r.geometry.grid.srs, "EPSG:28992");
    EXPECT_EQ(r.legend, v.legend); // names from flag_meanings, '_' back to spaces
}

TEST(VoxelNetcdfRead, FileFlagNamesWinCsvColoursApply) {
    test::TempDir dir("voxel_merge");
    auto v = geotopBlock(VoxelOrder::XFastest);
    v.legend = {{1, {"peat", "1", std::nullopt}}, {2, {"clay", "2", std::nullopt}}};
    NcLayout l;
    l.flags = true;
    test::writeTestNetcdf(dir / "m.nc", v, l);
    test::writeGeotopLegendCsv(dir / "legend.csv");
    VoxelNetcdfReadOptions o;
    o.legendCsv = dir / "legend.csv";
    auto r = readVoxelNetcdf(dir / "m.nc", o);
    auto geotop = test::geotopLithoklasseLegend();
    ASSERT_EQ(r.legend.size(), geotop.size()); // the CSV adds the codes the file lacks
    EXPECT_EQ(r.legend.at(1).name, "peat");
    EXPECT_EQ(r.legend.at(1).colour, geotop.at(1).colour);
    EXPECT_EQ(r.legend.at(5).name, "zand fijn");
}

/// Every dimension order and flip combination reads back voxel for voxel.
struct LayoutCase {
    std::string dims;
    std::array<bool, 3> descending;
};

class VoxelNetcdfReadLayouts : public ::testing::TestWithParam<LayoutCase> {};

TEST_P(VoxelNetcdfReadLayouts, EveryVoxelAndStacksMatch) {
    test::TempDir dir("voxel_layouts");
    auto v = geotopBlock();
    NcLayout l;
    l.coordText = {{"epsg", "EPSG:7415"}};
    l.dims = GetParam().dims;
    l.descending = GetParam().descending;
    test::writeTestNetcdf(dir / "v.nc", v, l);
    auto r = readVoxelNetcdf(dir / "v.nc");
    EXPECT_EQ(r.order, l.dims[2] == 'z' ? VoxelOrder::ZFastest : VoxelOrder::XFastest);
    test::expectSameVoxels(v, r);
    auto stacks = readVoxelNetcdfAsStacks(dir / "v.nc");
    EXPECT_EQ(stacks, buildStacks(r));
    EXPECT_EQ(stacks, buildStacks(v));
}

INSTANTIATE_TEST_SUITE_P(Orders, VoxelNetcdfReadLayouts,
                         ::testing::Values(LayoutCase{"zyx", {false, false, false}},
                                           LayoutCase{"zyx", {false, false, true}},
                                           LayoutCase{"zyx", {true, true, true}},
                                           LayoutCase{"zxy", {true, false, false}},
                                           LayoutCase{"xyz", {false, false, false}},
                                           LayoutCase{"xyz", {false, true, true}},
                                           LayoutCase{"yxz", {true, false, false}},
                                           LayoutCase{"yzx", {false, false, false}}),
                         [](const auto& p) {
                             std::string s = p.param.dims;
                             for (bool d : p.param.descending)
                                 s += d ? "D" : "A";
                             return s;
                         });

TEST(VoxelNetcdfRead, StacksOfGeotopFileEqualBuildStacksWithLegend) {
    test::TempDir dir("voxel_stacks_geotop");
    auto v = geotopBlock();
    test::writeTestNetcdf(dir / "g.nc", v, geotopLayout());
    test::writeGeotopLegendCsv(dir / "legend.csv");
    VoxelNetcdfReadOptions o;
    o.legendCsv = dir / "legend.csv";
    auto stacks = readVoxelNetcdfAsStacks(dir / "g.nc", o);
    EXPECT_EQ(stacks, buildStacks(readVoxelNetcdf(dir / "g.nc", o)));
    EXPECT_EQ(stacks.materials().size(), 1 + test::geotopLithoklasseLegend().size());
    EXPECT_TRUE(stacks.isCanonical());
}

TEST(VoxelNetcdfRead, SlabStacksOfZyxFileEqualBuildStacksWithLegend) {
    test::TempDir dir("voxel_stacks_zyx");
    auto v = geotopBlock(VoxelOrder::XFastest);
    v.legend = test::geotopLithoklasseLegend();
    NcLayout l;
    l.flags = true;
    l.descending = {false, true, true};
    l.coordText = {{"epsg", "7415"}};
    test::writeTestNetcdf(dir / "z.nc", v, l);
    test::writeGeotopLegendCsv(dir / "legend.csv");
    VoxelNetcdfReadOptions o;
    o.legendCsv = dir / "legend.csv";
    auto stacks = readVoxelNetcdfAsStacks(dir / "z.nc", o);
    EXPECT_EQ(stacks, buildStacks(readVoxelNetcdf(dir / "z.nc", o)));
    EXPECT_EQ(stacks, buildStacks(v));
    auto klei = stacks.materials().findByCode("2");
    ASSERT_TRUE(klei);
    EXPECT_EQ(stacks.materials().at(*klei).name, "klei");
}

TEST(VoxelNetcdfRead, CornerCoordinates) {
    test::TempDir dir("voxel_corner");
    auto v = geotopBlock();
    NcLayout l;
    l.corner = true;
    l.descending = {true, false, true};
    test::writeTestNetcdf(dir / "c.nc", v, l);
    VoxelNetcdfReadOptions o;
    o.coords = CoordinateMode::Corner;
    auto r = readVoxelNetcdf(dir / "c.nc", o);
    test::expectSameVoxels(v, r);
    // Read as centres, the same values put the grid half a cell lower.
    auto c = readVoxelNetcdf(dir / "c.nc");
    EXPECT_DOUBLE_EQ(c.geometry.grid.x0, v.geometry.grid.x0 - 50.0);
    EXPECT_DOUBLE_EQ(c.geometry.zBase, v.geometry.zBase - 0.25);
}

TEST(VoxelNetcdfRead, FloatCoordinatesOfLargeOrigins) {
    test::TempDir dir("voxel_float_coords");
    auto v = geotopBlock();
    NcLayout l;
    l.coordType = NC_FLOAT; // RD coordinates are exact in float; the step must not be irregular
    test::writeTestNetcdf(dir / "f.nc", v, l);
    test::expectSameVoxels(v, readVoxelNetcdf(dir / "f.nc"));
}

TEST(VoxelNetcdfRead, ClassicFormatAndVariableOption) {
    test::TempDir dir("voxel_classic");
    auto v = geotopBlock();
    NcLayout l;
    l.mode = 0;
    l.variable = "strat";
    test::writeTestNetcdf(dir / "c.nc", v, l);
    VoxelNetcdfReadOptions o;
    o.variable = "strat";
    test::expectSameVoxels(v, readVoxelNetcdf(dir / "c.nc", o));
}

TEST(VoxelNetcdfRead, ReportsReadingProgress) {
    test::TempDir dir("voxel_progress");
    auto v = geotopBlock();
    test::writeTestNetcdf(dir / "p.nc", v, geotopLayout());
    std::vector<double> seen;
    VoxelNetcdfReadOptions o;
    o.progress = [&](std::string_view stage, double f) {
        if (stage == "reading")
            seen.push_back(f);
    };
    readVoxelNetcdf(dir / "p.nc", o);
    ASSERT_FALSE(seen.empty());
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

TEST(VoxelNetcdfRead, SingleCellAxesUseResolution) {
    test::TempDir dir("voxel_column");
    test::LayeredSpec s;
    s.nx = 1, s.ny = 1, s.nz = 50;
    s.type = VoxelType::Int16;
    auto v = test::makeLayeredVolume(s);
    NcLayout l;
    l.dims = "xyz";
    l.resolution = true;
    test::writeTestNetcdf(dir / "col.nc", v, l);
    auto r = readVoxelNetcdf(dir / "col.nc");
    test::expectSameVoxels(v, r);
    EXPECT_DOUBLE_EQ(r.geometry.grid.dx, 100.0);
}

TEST(VoxelNetcdfRead, DepthAxisBoundsAndNumericEpsgCode) {
    // depth(positive down) slowest, a one-row y axis sized by its bounds, grid_mapping with a
    // numeric epsg_code.
    test::TempDir dir("voxel_depth");
    auto path = dir / "depth.nc";
    {
        test::NcBuilder f(path, NC_NETCDF4);
        int dd = f.dim("depth", 3), dy = f.dim("y", 1), dx = f.dim("x", 2), nv = f.dim("nv", 2);
        int depth = f.var("depth", NC_DOUBLE, {dd});
        f.text(depth, "positive", "down");
        f.text(depth, "standard_name", "depth");
        int y = f.var("y", NC_DOUBLE, {dy});
        f.text(y, "bounds", "y_bnds");
        int yb = f.var("y_bnds", NC_DOUBLE, {dy, nv});
        int x = f.var("x", NC_DOUBLE, {dx});
        int crs = f.var("crs", NC_INT, {});
        f.numbers(crs, "epsg_code", NC_INT, {28992});
        int v = f.var("units", NC_SHORT, {dd, dy, dx});
        f.text(v, "grid_mapping", "crs");
        f.endDef();
        const double dv[] = {0.5, 1.5, 2.5}, yv[] = {450012.5}, ybv[] = {450000, 450025},
                     xv[] = {10.5, 11.5};
        const short labels[] = {1, 2, 3, 4, 5, 6};
        nc_put_var_double(f.id(), depth, dv);
        nc_put_var_double(f.id(), y, yv);
        nc_put_var_double(f.id(), yb, ybv);
        nc_put_var_double(f.id(), x, xv);
        f.put(v, labels);
        ASSERT_EQ(f.close(), NC_NOERR);
    }
    auto r = readVoxelNetcdf(path);
    EXPECT_DOUBLE_EQ(r.geometry.zBase, -3.0);
    EXPECT_DOUBLE_EQ(r.geometry.dz, 1.0);
    EXPECT_DOUBLE_EQ(r.geometry.grid.y0, 450000.0);
    EXPECT_DOUBLE_EQ(r.geometry.grid.dy, 25.0);
    EXPECT_DOUBLE_EQ(r.geometry.grid.x0, 10.0);
    EXPECT_EQ(r.geometry.grid.srs, "EPSG:28992");
    EXPECT_EQ(r.label(0, 0, 0), 5); // the deepest voxel is the bottom one
    EXPECT_EQ(r.label(1, 0, 0), 6);
    EXPECT_EQ(r.label(0, 0, 2), 1);
    EXPECT_EQ(readVoxelNetcdfAsStacks(path), buildStacks(r));
}

} // namespace
} // namespace strata::io
