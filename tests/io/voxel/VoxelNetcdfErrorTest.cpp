// Bad voxel NetCDF input: every error is a strata error that starts with the file name and
// names what is wrong; nothing crashes or allocates what the file cannot hold.

#include "io/voxel/VoxelTestFiles.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strata::io {
namespace {

/// The error of reading a file, checked to be of type E and to start with the file name.
template <class E>
std::string readError(const std::filesystem::path& path, const VoxelNetcdfReadOptions& o = {}) {
    try {
        readVoxelNetcdf(path, o);
    } catch (const E& e) {
        std::string m = e.what();
        EXPECT_EQ(m.rfind(path.string(), 0), 0u) << m;
        return m;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error reading " << path;
    return {};
}

/// The bytes of a small valid classic (CDF-1) voxel file, 3 x 2 x 4 int8 labels "lithok" on
/// dimensions z, y, x (written as dir/ok.nc): the base of the forged headers.
std::string smallClassicFile(const test::TempDir& dir) {
    test::LayeredSpec s;
    s.nx = 3, s.ny = 2, s.nz = 4;
    s.type = VoxelType::Int8;
    test::NcLayout l;
    l.mode = 0;
    test::writeTestNetcdf(dir / "ok.nc", test::makeLayeredVolume(s), l);
    return test::readFile(dir / "ok.nc");
}

/// A file with x, y, z coordinates (sizes 3, 4, 5) and whatever `addVars` defines on them.
template <class F>
void writeGrid(const std::filesystem::path& path, F&& addVars,
               std::vector<double> x = {0.5, 1.5, 2.5}) {
    test::NcBuilder f(path, NC_NETCDF4);
    int dz = f.dim("z", 5), dy = f.dim("y", 4), dx = f.dim("x", x.size());
    f.var("z", NC_DOUBLE, {dz});
    f.var("y", NC_DOUBLE, {dy});
    int xv = f.var("x", NC_DOUBLE, {dx});
    addVars(f, std::vector<int>{dz, dy, dx});
    f.endDef();
    const double z[] = {0.5, 1.5, 2.5, 3.5, 4.5}, y[] = {0.5, 1.5, 2.5, 3.5};
    nc_put_var_double(f.id(), 0, z);
    nc_put_var_double(f.id(), 1, y);
    nc_put_var_double(f.id(), xv, x.data());
    ASSERT_EQ(f.close(), NC_NOERR);
}

void labelVar(test::NcBuilder& f, const std::vector<int>& d, const char* name = "lithok",
              nc_type t = NC_BYTE) {
    f.var(name, t, d);
}

TEST(VoxelNetcdfErrors, MissingFileAndNotNetcdf) {
    test::TempDir dir("voxel_err_files");
    auto m = readError<IoError>(dir / "missing.nc");
    EXPECT_NE(m.find("no such file"), std::string::npos);
    test::writeFile(dir / "text.nc", "this is not a NetCDF file\n");
    readError<IoError>(dir / "text.nc");
    EXPECT_THROW(readVoxelNetcdfAsStacks(dir / "missing.nc"), IoError);
}

TEST(VoxelNetcdfErrors, TruncatedFiles) {
    test::TempDir dir("voxel_err_trunc");
    test::LayeredSpec s;
    s.nx = 30, s.ny = 30, s.nz = 40;
    s.type = VoxelType::Int16;
    auto v = test::makeLayeredVolume(s);
    // netCDF itself zero-fills reads past the end of a classic file, so losing the last
    // few bytes must be noticed by the reader.
    struct Case {
        int mode;
        bool fewBytes;
    };
    for (auto [mode, fewBytes] :
         {Case{0, false}, Case{0, true}, Case{NC_64BIT_DATA, true}, Case{NC_NETCDF4, false}}) {
        test::NcLayout l;
        l.mode = mode;
        auto path = dir / ("t" + std::to_string(mode) + (fewBytes ? "few.nc" : ".nc"));
        test::writeTestNetcdf(path, v, l);
        auto size = std::filesystem::file_size(path);
        std::filesystem::resize_file(path, fewBytes ? size - 5 : size * 6 / 10);
        try {
            readVoxelNetcdf(path);
            ADD_FAILURE() << "truncated file read";
        } catch (const ParseError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path.string(), 0), 0u) << e.what();
        } catch (const IoError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path.string(), 0), 0u) << e.what();
        }
    }
}

TEST(VoxelNetcdfErrors, AbsurdDimensionsInClassicHeader) {
    test::TempDir dir("voxel_err_huge");
    auto path = dir / "huge.nc";
    {
        // 60000^3 labels: the header is valid, the data (216 TB) is not there.
        test::NcBuilder f(path, NC_64BIT_DATA);
        int fill = 0;
        nc_set_fill(f.id(), NC_NOFILL, &fill);
        int dz = f.dim("z", 60000), dy = f.dim("y", 60000), dx = f.dim("x", 60000);
        f.var("z", NC_DOUBLE, {dz});
        f.var("y", NC_DOUBLE, {dy});
        f.var("x", NC_DOUBLE, {dx});
        f.var("lithok", NC_BYTE, {dz, dy, dx});
        f.endDef();
        f.close(); // may fail to extend the file: only the header matters
    }
    std::filesystem::resize_file(path,
                                 std::min<std::uintmax_t>(std::filesystem::file_size(path), 4096));
    auto m = readError<ParseError>(path);
    EXPECT_NE(m.find("lithok"), std::string::npos) << m;
    EXPECT_THROW(readVoxelNetcdfAsStacks(path), ParseError);
}

TEST(VoxelNetcdfErrors, ForgedLengthsInClassicHeader) {
    // The netCDF library allocates what a classic header declares before reading it: a
    // forged name length or list size must be refused first.
    test::TempDir dir("voxel_err_forged");
    auto bytes = smallClassicFile(dir);
    // CDF-1: magic, numrecs, NC_DIMENSION, count, then the first name's length at byte 16.
    ASSERT_EQ(bytes.substr(0, 4), std::string("CDF\x01"));
    auto name = bytes, count = bytes;
    name.replace(16, 4, std::string("\x7f\xff\xff\xf0", 4));
    count.replace(12, 4, std::string("\x3f\xff\xff\xff", 4));
    test::writeFile(dir / "name.nc", name);
    test::writeFile(dir / "count.nc", count);
    auto m = readError<ParseError>(dir / "name.nc");
    EXPECT_NE(m.find("classic NetCDF header is damaged"), std::string::npos) << m;
    m = readError<ParseError>(dir / "count.nc");
    EXPECT_NE(m.find("runs past the end"), std::string::npos) << m;
    test::writeFile(dir / "head.nc", bytes.substr(0, 40));
    readError<ParseError>(dir / "head.nc");
}

TEST(VoxelNetcdfErrors, EmptyListsWithAnyTagAreWalkedOver) {
    // libnetcdf reads the tag of a list only when its count is not 0; the header walk once
    // stopped at such a tag and left the rest unchecked, and a forged count behind it made
    // libnetcdf allocate 9 GB for a 140-byte file (found by voxelnc_reader_fuzz).
    test::TempDir dir("voxel_err_tag");
    auto bytes = smallClassicFile(dir);
    // CDF-1: magic, numrecs, NC_DIMENSION, 3, then z, y, x (name length, 1 padded letter,
    // length): 16 + 3 * 12 = 52 is the global attribute list, 60 the variable list.
    ASSERT_EQ(bytes.substr(0, 16), std::string("CDF\x01\0\0\0\0\0\0\0\x0a\0\0\0\x03", 16));
    ASSERT_EQ(bytes.substr(52, 8), std::string(8, '\0')) << "global attributes are ABSENT";
    ASSERT_EQ(bytes.substr(60, 4), std::string("\0\0\0\x0b", 4));
    auto tagged = bytes;
    tagged.replace(52, 4, std::string("\0\x72\0\0", 4)); // any tag, count 0
    test::writeFile(dir / "tagged.nc", tagged);
    EXPECT_NO_THROW((void)readVoxelNetcdf(dir / "tagged.nc")); // libnetcdf reads it too
    auto forged = tagged;
    forged.replace(64, 4, std::string("\x3f\xff\xff\xff", 4)); // 2^30 variables
    test::writeFile(dir / "forged.nc", forged);
    auto m = readError<ParseError>(dir / "forged.nc");
    EXPECT_NE(m.find("classic NetCDF header is damaged"), std::string::npos) << m;
    EXPECT_NE(m.find("runs past the end"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, DimensionIdsOutOfRangeAreRefusedByTheWalk) {
    // A forged CDF-1 header naming dimension id 64 of 3 (voxelnc_reader_fuzz, 671 bytes):
    // libnetcdf refuses it ("Invalid argument") but only after going past 2 GB under ASan, so
    // the header walk refuses it first, naming the variable and the id.
    test::TempDir dir("voxel_err_dimid");
    auto bytes = smallClassicFile(dir);
    ASSERT_EQ(bytes.substr(0, 4), std::string("CDF\x01"));
    // The label variable: name length 6, "lithok" padded to 8, rank 3, then its dimension ids.
    const auto at = bytes.find(std::string("\0\0\0\x06lithok\0\0\0\0\0\x03", 16));
    ASSERT_NE(at, std::string::npos);
    auto forged = bytes;
    forged.replace(at + 16 + 8, 4, std::string("\0\0\0\x40", 4)); // the last id: 64
    test::writeFile(dir / "dimid.nc", forged);
    auto m = readError<ParseError>(dir / "dimid.nc");
    EXPECT_NE(m.find("classic NetCDF header is damaged"), std::string::npos) << m;
    EXPECT_NE(m.find("variable 'lithok' uses dimension id 64, but the header defines 3 "
                     "dimensions (ids 0 to 2)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("damaged or forged"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, TwoDimensionalVariable) {
    test::TempDir dir("voxel_err_2d");
    writeGrid(dir / "2d.nc", [](auto& f, const auto& d) {
        f.var("surface", NC_INT, {d[1], d[2]});
    });
    auto m = readError<ParseError>(dir / "2d.nc");
    EXPECT_NE(m.find("no integer 3-D variable"), std::string::npos) << m;
    VoxelNetcdfReadOptions o;
    o.variable = "surface";
    m = readError<ParseError>(dir / "2d.nc", o);
    EXPECT_NE(m.find("'surface' has 2 dimension"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, FloatAndInt64Variables) {
    test::TempDir dir("voxel_err_float");
    writeGrid(dir / "f.nc", [](auto& f, const auto& d) { labelVar(f, d, "density", NC_FLOAT); });
    auto m = readError<ParseError>(dir / "f.nc");
    EXPECT_NE(m.find("'density' (float)"), std::string::npos) << m;
    VoxelNetcdfReadOptions o;
    o.variable = "density";
    m = readError<ParseError>(dir / "f.nc", o);
    EXPECT_NE(m.find("'density' has type float"), std::string::npos) << m;
    writeGrid(dir / "i64.nc", [](auto& f, const auto& d) { labelVar(f, d, "big", NC_INT64); });
    m = readError<UnsupportedError>(dir / "i64.nc");
    EXPECT_NE(m.find("'big' has type int64"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, TwoIntegerVariablesNeedVar) {
    test::TempDir dir("voxel_err_two");
    writeGrid(dir / "two.nc", [](auto& f, const auto& d) {
        labelVar(f, d, "lithok");
        labelVar(f, d, "strat", NC_SHORT);
    });
    auto m = readError<ParseError>(dir / "two.nc");
    EXPECT_NE(m.find("'lithok', 'strat'"), std::string::npos) << m;
    EXPECT_NE(m.find("--var"), std::string::npos) << m;
    VoxelNetcdfReadOptions o;
    o.variable = "strat";
    EXPECT_EQ(readVoxelNetcdf(dir / "two.nc", o).type, VoxelType::Int16);
    o.variable = "nope";
    m = readError<ParseError>(dir / "two.nc", o);
    EXPECT_NE(m.find("no variable 'nope'"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, BadCoordinates) {
    test::TempDir dir("voxel_err_coords");
    auto lith = [](auto& f, const auto& d) { labelVar(f, d); };
    struct Case {
        std::vector<double> x;
        const char* expect;
    };
    const Case cases[] = {
        {{0.5, std::nan(""), 2.5}, "'x': value at index 1 is nan"},
        {{0.5, 2.5, 1.5}, "'x' is not strictly monotonic at index 2"},
        {{0.5, 0.5, 1.5}, "'x' is not strictly monotonic at index 1"},
        {{0.5, 1.5, 2.6}, "'x' has irregular spacing at index 1"},
    };
    int n = 0;
    for (const auto& c : cases) {
        auto path = dir / ("c" + std::to_string(n++) + ".nc");
        writeGrid(path, lith, c.x);
        auto m = readError<ParseError>(path);
        EXPECT_NE(m.find(c.expect), std::string::npos) << m;
    }
    auto path = dir / "single.nc";
    writeGrid(path, lith, {0.5});
    auto m = readError<ParseError>(path);
    EXPECT_NE(m.find("'x' has a single value"), std::string::npos) << m;
    EXPECT_NE(m.find("resolution"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, MissingCoordinateVariableAndBadAttributes) {
    test::TempDir dir("voxel_err_attrs");
    {
        test::NcBuilder f(dir / "nocoord.nc", NC_NETCDF4);
        int a = f.dim("a", 2), b = f.dim("b", 2), c = f.dim("c", 2);
        f.var("lithok", NC_BYTE, {a, b, c});
        ASSERT_EQ(f.close(), NC_NOERR);
    }
    auto m = readError<ParseError>(dir / "nocoord.nc");
    EXPECT_NE(m.find("dimension 'a' has no coordinate variable"), std::string::npos) << m;
    writeGrid(dir / "flags.nc", [](auto& f, const auto& d) {
        int v = f.var("lithok", NC_BYTE, d);
        f.numbers(v, "flag_values", NC_BYTE, {1, 2, 3});
        f.text(v, "flag_meanings", "clay sand");
    });
    m = readError<ParseError>(dir / "flags.nc");
    EXPECT_NE(m.find("flag_meanings has 2 words but flag_values has 3"), std::string::npos) << m;
    writeGrid(dir / "gm.nc", [](auto& f, const auto& d) {
        int v = f.var("lithok", NC_BYTE, d);
        f.text(v, "grid_mapping", "nowhere");
    });
    m = readError<ParseError>(dir / "gm.nc");
    EXPECT_NE(m.find("grid_mapping = \"nowhere\" names no variable"), std::string::npos) << m;
    writeGrid(dir / "fill.nc", [](auto& f, const auto& d) {
        int v = f.var("lithok", NC_SHORT, d);
        f.numbers(v, "missing_value", NC_DOUBLE, {0.5});
    });
    m = readError<ParseError>(dir / "fill.nc");
    EXPECT_NE(m.find("missing_value"), std::string::npos) << m;
}

TEST(VoxelNetcdfErrors, MissingLegendCsv) {
    test::TempDir dir("voxel_err_legend");
    writeGrid(dir / "ok.nc", [](auto& f, const auto& d) { labelVar(f, d); });
    VoxelNetcdfReadOptions o;
    o.legendCsv = dir / "nolegend.csv";
    EXPECT_THROW(readVoxelNetcdf(dir / "ok.nc", o), IoError);
    o.legendCsv.reset();
    EXPECT_EQ(readVoxelNetcdf(dir / "ok.nc", o).geometry.voxelCount(), 60u);
}

} // namespace
} // namespace strata::io
