// Writing voxel NetCDF files: round trips for every label type and order, the CF attributes
// other tools rely on, deterministic bytes, and extreme shapes.

#include "io/voxel/VoxelTestFiles.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

/// Labels each type can hold, including its extremes, so narrowing would show.
std::vector<std::int64_t> paletteFor(VoxelType t) {
    switch (t) {
    case VoxelType::Int8:
        return {-128, -5, 0, 3, 127};
    case VoxelType::UInt8:
        return {0, 1, 7, 200, 254};
    case VoxelType::Int16:
        return {-32768, -300, 0, 1000, 32767};
    case VoxelType::UInt16:
        return {0, 300, 40000, 65534};
    case VoxelType::Int32:
        return {-2000000000, -1, 70000, 2147483647};
    }
    return {};
}

std::int64_t nodataFor(VoxelType t) {
    return t == VoxelType::UInt8    ? 255
           : t == VoxelType::UInt16 ? 65535
                                    : voxelTypeRange(t).first + 1;
}

VoxelVolume sample(VoxelType t, VoxelOrder order) {
    test::LayeredSpec s;
    s.nx = 11, s.ny = 7, s.nz = 29;
    s.type = t;
    s.order = order;
    s.palette = paletteFor(t);
    s.nodata = nodataFor(t);
    auto v = test::makeLayeredVolume(s);
    std::uint8_t c = 10;
    for (auto code : s.palette) {
        // Spaces, parentheses and a comma: flag_meanings cannot hold them, names must survive.
        v.legend[code] = {"unit (" + std::to_string(code) + "), sandy", std::to_string(code),
                          c % 20 == 0 ? std::nullopt : std::optional<Rgb>(Rgb{c, 2, 3})};
        c = std::uint8_t(c + 10);
    }
    return v;
}

std::string attText(int nc, int var, const char* name) {
    std::size_t len = 0;
    if (nc_inq_attlen(nc, var, name, &len) != NC_NOERR)
        return "<missing>";
    std::string s(len, '\0');
    nc_get_att_text(nc, var, name, s.data());
    return s;
}

class VoxelNetcdfWriteTypes : public ::testing::TestWithParam<std::tuple<VoxelType, VoxelOrder>> {};

TEST_P(VoxelNetcdfWriteTypes, RoundTripEveryVoxelGeometryNodataLegend) {
    auto [type, order] = GetParam();
    test::TempDir dir("voxel_write_types");
    auto v = sample(type, order);
    writeVoxelNetcdf(v, dir / "v.nc");
    auto r = readVoxelNetcdf(dir / "v.nc");
    EXPECT_EQ(r.order, VoxelOrder::XFastest); // the file is z slowest, x fastest
    test::expectSameVoxels(v, r);
    EXPECT_EQ(r.legend, v.legend);
    EXPECT_EQ(r.geometry.grid.srs, v.geometry.grid.srs);
    EXPECT_EQ(readVoxelNetcdfAsStacks(dir / "v.nc"), buildStacks(v));

    int nc = -1;
    ASSERT_EQ(nc_open((dir / "v.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
    int var = -1, ndims = 0, dims[3];
    nc_type t = NC_NAT;
    ASSERT_EQ(nc_inq_varid(nc, "lithok", &var), NC_NOERR);
    nc_inq_var(nc, var, nullptr, &t, &ndims, dims, nullptr);
    const nc_type expected[] = {NC_BYTE, NC_UBYTE, NC_SHORT, NC_USHORT, NC_INT};
    EXPECT_EQ(t, expected[int(type)]);
    ASSERT_EQ(ndims, 3);
    char name[NC_MAX_NAME + 1];
    const char* order3[] = {"z", "y", "x"};
    for (int d = 0; d < 3; ++d) {
        nc_inq_dimname(nc, dims[d], name);
        EXPECT_STREQ(name, order3[d]);
    }
    nc_close(nc);
}

INSTANTIATE_TEST_SUITE_P(
    All, VoxelNetcdfWriteTypes,
    ::testing::Combine(::testing::Values(VoxelType::Int8, VoxelType::UInt8, VoxelType::Int16,
                                         VoxelType::UInt16, VoxelType::Int32),
                       ::testing::Values(VoxelOrder::XFastest, VoxelOrder::ZFastest)),
    [](const auto& p) {
        return std::string(voxelTypeName(std::get<0>(p.param))) +
               (std::get<1>(p.param) == VoxelOrder::XFastest ? "_xfastest" : "_zfastest");
    });

TEST(VoxelNetcdfWrite, CfAttributesForOtherTools) {
    test::TempDir dir("voxel_write_cf");
    auto v = sample(VoxelType::Int8, VoxelOrder::ZFastest);
    v.legend = test::geotopLithoklasseLegend();
    writeVoxelNetcdf(v, dir / "cf.nc");
    int nc = -1, var = -1, x = -1, z = -1, crs = -1;
    ASSERT_EQ(nc_open((dir / "cf.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
    ASSERT_EQ(nc_inq_varid(nc, "lithok", &var), NC_NOERR);
    ASSERT_EQ(nc_inq_varid(nc, "x", &x), NC_NOERR);
    ASSERT_EQ(nc_inq_varid(nc, "z", &z), NC_NOERR);
    ASSERT_EQ(nc_inq_varid(nc, "crs", &crs), NC_NOERR);
    EXPECT_EQ(attText(nc, x, "units"), "m");
    EXPECT_EQ(attText(nc, x, "axis"), "X");
    EXPECT_EQ(attText(nc, x, "standard_name"), "projection_x_coordinate");
    EXPECT_EQ(attText(nc, z, "axis"), "Z");
    EXPECT_EQ(attText(nc, var, "grid_mapping"), "crs");
    EXPECT_EQ(attText(nc, crs, "epsg_code"), "EPSG:7415");
    auto meanings = attText(nc, var, "flag_meanings");
    EXPECT_NE(meanings.find("organisch_materiaal__veen_"), std::string::npos) << meanings;
    EXPECT_EQ(meanings.find(' ', meanings.find("organisch")), meanings.find(" klei"));
    signed char fill = 0;
    ASSERT_EQ(nc_get_att_schar(nc, var, "_FillValue", &fill), NC_NOERR);
    EXPECT_EQ(fill, nodataFor(VoxelType::Int8));
    int deflate = 0, shuffle = 0, level = 0;
    nc_inq_var_deflate(nc, var, &shuffle, &deflate, &level);
    EXPECT_EQ(deflate, 1);
    EXPECT_EQ(shuffle, 1);
    EXPECT_EQ(level, 4);
    nc_close(nc);
    auto r = readVoxelNetcdf(dir / "cf.nc");
    EXPECT_EQ(r.legend, v.legend); // exact names and colours survive
}

TEST(VoxelNetcdfWrite, DeterministicBytesAndNoTemporaryLeft) {
    test::TempDir dir("voxel_write_det");
    auto v = sample(VoxelType::UInt16, VoxelOrder::ZFastest);
    writeVoxelNetcdf(v, dir / "a.nc");
    writeVoxelNetcdf(v, dir / "b.nc");
    EXPECT_EQ(test::readFile(dir / "a.nc"), test::readFile(dir / "b.nc"));
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path()))
        ++files;
    EXPECT_EQ(files, 2);
}

TEST(VoxelNetcdfWrite, RejectedVolumeLeavesOldFileUntouched) {
    test::TempDir dir("voxel_write_bad");
    test::writeFile(dir / "old.nc", "old");
    auto v = sample(VoxelType::Int8, VoxelOrder::XFastest);
    v.data.pop_back();
    EXPECT_THROW(writeVoxelNetcdf(v, dir / "old.nc"), ValueError);
    v = sample(VoxelType::Int8, VoxelOrder::XFastest);
    v.nodata = 300;
    EXPECT_THROW(writeVoxelNetcdf(v, dir / "old.nc"), ValueError);
    VoxelNetcdfWriteOptions o;
    o.variable = "x";
    EXPECT_THROW(writeVoxelNetcdf(sample(VoxelType::Int8, VoxelOrder::XFastest), dir / "old.nc", o),
                 ValueError);
    EXPECT_EQ(test::readFile(dir / "old.nc"), "old");
}

TEST(VoxelNetcdfWrite, UncompressedAndProgress) {
    test::TempDir dir("voxel_write_plain");
    auto v = sample(VoxelType::Int32, VoxelOrder::XFastest);
    VoxelNetcdfWriteOptions o;
    o.deflateLevel = 0;
    double last = 0;
    o.progress = [&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "writing");
        last = f;
    };
    writeVoxelNetcdf(v, dir / "p.nc", o);
    EXPECT_DOUBLE_EQ(last, 1.0);
    test::expectSameVoxels(v, readVoxelNetcdf(dir / "p.nc"));
}

TEST(VoxelNetcdfWrite, TallColumnAlternatingEveryVoxel) {
    // 1 x 1 x 70000: more layers than a 16-bit count, a material change at every voxel.
    test::TempDir dir("voxel_write_column");
    VoxelGeometry g;
    g.grid = {120000.0, 480000.0, 25.0, 25.0, 1, 1, "EPSG:28992"};
    g.zBase = -3500.0, g.dz = 0.05, g.nz = 70000;
    auto v = VoxelVolume::allocate(g, VoxelType::UInt8, VoxelOrder::ZFastest);
    for (std::uint32_t k = 0; k < g.nz; ++k)
        v.setLabel(0, 0, k, 1 + k % 2);
    writeVoxelNetcdf(v, dir / "col.nc");
    auto r = readVoxelNetcdf(dir / "col.nc");
    test::expectSameVoxels(v, r);
    auto stacks = readVoxelNetcdfAsStacks(dir / "col.nc");
    EXPECT_EQ(stacks.stack(0).size(), 70000u);
    EXPECT_EQ(stacks, buildStacks(v));
}

TEST(VoxelNetcdfWrite, LargeOriginsWithDecimetreCells) {
    test::TempDir dir("voxel_write_origin");
    test::LayeredSpec s;
    s.nx = 40, s.ny = 30, s.nz = 20;
    s.x0 = 1.0e7 + 0.3, s.y0 = 9.9e6 - 0.7, s.dx = 0.1, s.dy = 0.1, s.zBase = 1234.5, s.dz = 0.1;
    auto v = test::makeLayeredVolume(s);
    writeVoxelNetcdf(v, dir / "o.nc");
    auto r = readVoxelNetcdf(dir / "o.nc");
    test::expectSameVoxels(v, r, 1e-12);
    EXPECT_NEAR(r.geometry.grid.dx, 0.1, 1e-10);
    EXPECT_NEAR(r.geometry.grid.x0, v.geometry.grid.x0, 1e-6);
}

TEST(VoxelNetcdfWrite, NoSrsNoNodataNoLegend) {
    test::TempDir dir("voxel_write_bare");
    auto v = sample(VoxelType::UInt8, VoxelOrder::XFastest);
    v.geometry.grid.srs.clear();
    v.nodata.reset();
    v.legend.clear();
    writeVoxelNetcdf(v, dir / "b.nc");
    auto r = readVoxelNetcdf(dir / "b.nc");
    test::expectSameVoxels(v, r);
    EXPECT_EQ(r.geometry.grid.srs, "");
    EXPECT_TRUE(r.legend.empty());
}

} // namespace
} // namespace strata::io
