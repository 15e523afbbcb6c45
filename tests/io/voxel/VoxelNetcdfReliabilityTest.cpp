// Voxel files written by Strata: exact names as a char array (HDF5 1.10 crashes on damaged
// variable-length strings), a Fletcher32 checksum on every array, older files with the
// NC_STRING attribute material_names still read, damaged labels reported as a checksum error.

#include "io/voxel/VoxelTestFiles.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

using namespace strata;
using namespace strata::io;

namespace {

VoxelVolume namedVolume() {
    test::LayeredSpec s;
    s.nx = 9, s.ny = 7, s.nz = 24;
    auto v = test::makeLayeredVolume(s);
    for (std::int64_t code = 1; code <= 9; ++code)
        v.legend[code] = {"unit " + std::to_string(code) + ", sandy (grijs)", std::to_string(code),
                          std::nullopt};
    return v;
}

void ok(int status, const char* what) {
    ASSERT_EQ(status, NC_NOERR) << what << ": " << nc_strerror(status);
}

TEST(VoxelNetcdfReliability, namesAreACharArrayAndEveryArrayIsChecksummed) {
    test::TempDir dir("voxel_rel");
    writeVoxelNetcdf(namedVolume(), dir / "v.nc");
    int nc = -1;
    ok(nc_open((dir / "v.nc").c_str(), NC_NOWRITE, &nc), "open");
    int names = -1, lithok = -1;
    ok(nc_inq_varid(nc, "material_name", &names), "material_name");
    nc_type t = NC_NAT;
    int ndims = 0;
    ok(nc_inq_var(nc, names, nullptr, &t, &ndims, nullptr, nullptr), "inq");
    EXPECT_EQ(t, NC_CHAR);
    EXPECT_EQ(ndims, 2);
    ok(nc_inq_varid(nc, "lithok", &lithok), "lithok");
    EXPECT_NE(nc_inq_att(nc, lithok, "material_names", nullptr, nullptr), NC_NOERR)
        << "no variable-length string attribute any more";
    int nvars = 0;
    ok(nc_inq_nvars(nc, &nvars), "nvars");
    for (int v = 0; v < nvars; ++v) {
        char name[NC_MAX_NAME + 1] = {};
        int fletcher = 0;
        ok(nc_inq_var(nc, v, name, nullptr, &ndims, nullptr, nullptr), "inq");
        ok(nc_inq_var_fletcher32(nc, v, &fletcher), "fletcher32");
        if (ndims > 0) {
            EXPECT_TRUE(fletcher) << name << " has no checksum";
        }
    }
    nc_close(nc);
}

TEST(VoxelNetcdfReliability, exactNamesRoundTripAndOldStringAttributesStillRead) {
    test::TempDir dir("voxel_rel");
    auto v = namedVolume();
    writeVoxelNetcdf(v, dir / "v.nc");
    EXPECT_EQ(readVoxelNetcdf(dir / "v.nc").legend, v.legend);

    // An older Strata file: flag_meanings plus the exact names as the NC_STRING attribute
    // material_names, written with the netCDF C API (no material_name char array).
    test::NcLayout layout;
    layout.flags = true;
    test::writeTestNetcdf(dir / "old.nc", v, layout);
    int nc = -1;
    ok(nc_open((dir / "old.nc").c_str(), NC_WRITE, &nc), "open");
    int labels = -1;
    ok(nc_inq_varid(nc, "lithok", &labels), "lithok");
    ok(nc_redef(nc), "redef");
    std::vector<const char*> p;
    for (const auto& [code, m] : v.legend) p.push_back(m.name.c_str());
    ok(nc_put_att_string(nc, labels, "material_names", p.size(), p.data()), "material_names");
    ok(nc_close(nc), "close");
    auto r = readVoxelNetcdf(dir / "old.nc");
    ASSERT_EQ(r.legend.size(), v.legend.size());
    for (const auto& [code, m] : v.legend) EXPECT_EQ(r.legend.at(code).name, m.name) << code;
}

TEST(VoxelNetcdfReliability, damagedLabelsAreAChecksumError) {
    test::TempDir dir("voxel_rel");
    auto v = namedVolume();
    VoxelNetcdfWriteOptions o;
    o.deflateLevel = 0; // the labels stand in the file as in memory (z slowest, x fastest)
    writeVoxelNetcdf(v, dir / "v.nc", o);
    std::string bytes = test::readFile(dir / "v.nc");
    const std::string slab(reinterpret_cast<const char*>(v.data.data()) + 9 * 7 * 20, 9 * 7);
    auto at = bytes.find(slab);
    ASSERT_NE(at, std::string::npos);
    bytes[at + 3] = char(bytes[at + 3] ^ 0x01);
    test::writeFile(dir / "v.nc", bytes);
    try {
        (void)readVoxelNetcdf(dir / "v.nc");
        ADD_FAILURE() << "damaged labels were read";
    } catch (const IoError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find((dir / "v.nc").string()), std::string::npos) << m;
        EXPECT_NE(m.find("variable 'lithok': checksum error"), std::string::npos) << m;
    }
}

} // namespace
