// Stack NetCDF reader robustness: missing, foreign, truncated, inconsistent and forged files
// must fail with the documented exception type and a message naming the file.

#include "StackNetcdfTestUtil.hpp"
#include "support/TempDir.hpp"

#include <cmath>
#include <fstream>
#include <limits>

namespace strata::io {
namespace {
using namespace testutil;
using test::TempDir;

/// A valid file of a 4 x 3 grid with some empty stacks, and the grid itself.
struct ValidFile {
    TempDir dir{"stacknc_bad"};
    StackGrid grid = patternGrid(4, 3, 5);
    std::filesystem::path path = dir / "valid.nc";
    ValidFile() { writeStackNetcdf(grid, path); }
    /// First interval of the first stack with at least two intervals.
    std::size_t firstPairStart() const {
        for (std::uint64_t c = 0; c < grid.cellCount(); ++c)
            if (grid.stack(c).size() >= 2) return grid.offsets()[c];
        throw std::logic_error("no stack with two intervals");
    }
};

TEST(StackNetcdfBadInput, MissingFile) {
    TempDir dir("stacknc_bad");
    expectReadError<IoError>(dir / "nothing.nc", "no such file");
}

TEST(StackNetcdfBadInput, TextFileNamedNc) {
    TempDir dir("stacknc_bad");
    test::writeFile(dir / "notes.nc", "this is not a netCDF file\n");
    expectReadError<IoError>(dir / "notes.nc", "NetCDF");
}

TEST(StackNetcdfBadInput, TruncatedFile) {
    ValidFile f;
    std::string bytes = test::readFile(f.path);
    auto cut = f.dir / "cut.nc";
    test::writeFile(cut, bytes.substr(0, bytes.size() / 2));
    try {
        (void)readStackNetcdf(cut);
        ADD_FAILURE() << "a truncated file was read";
    } catch (const Error& e) {
        EXPECT_TRUE(dynamic_cast<const IoError*>(&e) || dynamic_cast<const ParseError*>(&e))
            << e.what();
        EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(isStackNetcdf(cut));
}

TEST(StackNetcdfBadInput, NotAStackFile) {
    TempDir dir("stacknc_bad");
    int id = -1;
    ncOk(nc_create((dir / "plain.nc").c_str(), NC_NETCDF4, &id), "create");
    ncOk(nc_close(id), "close");
    expectReadError<ParseError>(dir / "plain.nc", "strata_format");
}

/// The CDL text of a file (ncdump), to be edited and compiled back with ncgen.
std::string cdlOf(const std::filesystem::path& path) {
    if (!haveProgram("ncdump") || !haveProgram("ncgen")) {
        ADD_FAILURE() << "ncdump/ncgen not found on PATH; install netcdf-bin";
        return {};
    }
    int status = 0;
    std::string cdl = runCommand("ncdump '" + path.string() + "'", status);
    EXPECT_EQ(status, 0) << cdl;
    return cdl;
}

/// Compile CDL text into a NetCDF-4 file.
void ncgen(const std::string& cdl, const std::filesystem::path& out) {
    auto cdlPath = out;
    cdlPath.replace_extension(".cdl");
    test::writeFile(cdlPath, cdl);
    int status = 0;
    auto log = runCommand("ncgen -k nc4 -o '" + out.string() + "' '" + cdlPath.string() + "'",
                          status);
    ASSERT_EQ(status, 0) << log;
}

/// Replace every occurrence of `from` (which must occur) in a text.
void replaceAll(std::string& text, const std::string& from, const std::string& to) {
    ASSERT_NE(text.find(from), std::string::npos) << "'" << from << "' not in:\n" << text;
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

TEST(StackNetcdfBadInput, RenamedTopVariable) {
    ValidFile f;
    // Renamed in CDL: nc_rename_var corrupts NetCDF-4 files (Unidata/netcdf-c#2070).
    std::string cdl = cdlOf(f.path);
    replaceAll(cdl, "float top(interval)", "float top_old(interval)");
    replaceAll(cdl, "\t\ttop:", "\t\ttop_old:");
    replaceAll(cdl, "\n top = ", "\n top_old = ");
    auto renamed = f.dir / "renamed.nc";
    ncgen(cdl, renamed);
    expectReadError<ParseError>(renamed,
                                "variable 'top' is missing; expected float top(interval)");
}

TEST(StackNetcdfBadInput, TopOfTheWrongType) {
    ValidFile f;
    std::string cdl = cdlOf(f.path);
    replaceAll(cdl, "float top(interval)", "double top(interval)");
    auto path = f.dir / "double_top.nc";
    ncgen(cdl, path);
    expectReadError<ParseError>(path, "is double top(interval); expected float top(interval)");
}

TEST(StackNetcdfBadInput, StackSizeOnTheWrongDimension) {
    ValidFile f;
    std::string cdl = cdlOf(f.path);
    replaceAll(cdl, "int stack_size(cell)", "int stack_size(y, x)");
    auto path = f.dir / "stack_size_2d.nc";
    ncgen(cdl, path);
    expectReadError<ParseError>(path, "is int stack_size(y, x); expected int stack_size(cell)");
}

TEST(StackNetcdfBadInput, MissingSampleDimensionAttribute) {
    ValidFile f;
    {
        EditFile e(f.path);
        ncOk(nc_redef(e.id()), "redef");
        ncOk(nc_del_att(e.id(), e.var("stack_size"), "sample_dimension"), "delete");
    }
    expectReadError<ParseError>(f.path, "sample_dimension");
}

TEST(StackNetcdfBadInput, MissingGridAttribute) {
    ValidFile f;
    {
        EditFile e(f.path);
        ncOk(nc_redef(e.id()), "redef");
        ncOk(nc_del_att(e.id(), NC_GLOBAL, "dx"), "delete");
    }
    expectReadError<ParseError>(f.path, "global attribute dx");
}

TEST(StackNetcdfBadInput, NewerFormatVersion) {
    ValidFile f;
    {
        EditFile e(f.path);
        int two = 2;
        ncOk(nc_put_att_int(e.id(), NC_GLOBAL, "strata_format_version", NC_INT, 1, &two), "put");
    }
    expectReadError<UnsupportedError>(f.path, "version 2");
}

TEST(StackNetcdfBadInput, StackSizesSummingWrong) {
    ValidFile f;
    {
        EditFile e(f.path);
        e.put<int>("stack_size", 1, e.get<int>("stack_size", 1) + 1);
    }
    expectReadError<ValueError>(f.path, "stack_size");
}

TEST(StackNetcdfBadInput, StackSizesTooSmall) {
    ValidFile f;
    {
        EditFile e(f.path);
        e.put<int>("stack_size", 1, e.get<int>("stack_size", 1) - 1);
    }
    expectReadError<ValueError>(f.path, "stack_size sums to");
}

TEST(StackNetcdfBadInput, NegativeStackSize) {
    ValidFile f;
    {
        EditFile e(f.path);
        e.put<int>("stack_size", 2, -1);
    }
    expectReadError<ValueError>(f.path, "stack_size of cell (2, 0) is -1");
}

TEST(StackNetcdfBadInput, NanTop) {
    ValidFile f;
    {
        EditFile e(f.path);
        e.put<float>("top", f.firstPairStart() + 1, std::numeric_limits<float>::quiet_NaN());
    }
    expectReadError<ValueError>(f.path, "top is not finite");
}

TEST(StackNetcdfBadInput, DecreasingTops) {
    ValidFile f;
    const std::size_t k = f.firstPairStart();
    {
        EditFile e(f.path);
        float a = e.get<float>("top", k), b = e.get<float>("top", k + 1);
        e.put<float>("top", k, b);
        e.put<float>("top", k + 1, a);
    }
    expectReadError<ValueError>(f.path, "tops must strictly increase");
}

TEST(StackNetcdfBadInput, MaterialOutsideTheTable) {
    ValidFile f;
    {
        EditFile e(f.path);
        e.put<unsigned short>("material", 0,
                              static_cast<unsigned short>(f.grid.materials().size()));
    }
    expectReadError<ValueError>(f.path, "is not in the material table");
}

TEST(StackNetcdfBadInput, MaterialIdsOutOfOrder) {
    ValidFile f;
    {
        EditFile e(f.path);
        e.put<unsigned short>("material_id", 2, 9);
    }
    expectReadError<ParseError>(f.path, "material_id[2] is 9");
}

/// Define the variables the reader checks before it bounds the sizes.
void defineStackHeader(int id, std::size_t intervalLength, std::size_t nx) {
    auto text = [&](int var, const char* name, const std::string& v) {
        ncOk(nc_put_att_text(id, var, name, v.size(), v.c_str()), name);
    };
    text(NC_GLOBAL, "strata_format", "sbrt-stacks");
    int one = 1;
    ncOk(nc_put_att_int(id, NC_GLOBAL, "strata_format_version", NC_INT, 1, &one), "version");
    for (const char* name : {"x0", "y0", "dx", "dy"}) {
        double v = 1.0;
        ncOk(nc_put_att_double(id, NC_GLOBAL, name, NC_DOUBLE, 1, &v), name);
    }
    int x = -1, y = -1, cell = -1, interval = -1, var = -1;
    ncOk(nc_def_dim(id, "x", nx, &x), "x");
    ncOk(nc_def_dim(id, "y", 1, &y), "y");
    ncOk(nc_def_dim(id, "cell", nx, &cell), "cell");
    ncOk(nc_def_dim(id, "interval", intervalLength, &interval), "interval");
    ncOk(nc_def_var(id, "z_base", NC_DOUBLE, 0, nullptr, &var), "z_base");
    ncOk(nc_def_var(id, "stack_size", NC_INT, 1, &cell, &var), "stack_size");
    text(var, "sample_dimension", "interval");
    ncOk(nc_def_var(id, "material", NC_USHORT, 1, &interval, &var), "material");
    ncOk(nc_def_var(id, "top", NC_FLOAT, 1, &interval, &var), "top");
}

TEST(StackNetcdfBadInput, ForgedHugeIntervalDimensionInClassicFile) {
    TempDir dir("stacknc_bad");
    auto path = dir / "forged.nc";
    int id = -1;
    // CDF-5 is the classic (uncompressed) format that has ushort.
    ncOk(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_DATA, &id), "create");
    defineStackHeader(id, NC_UNLIMITED, 2);
    ncOk(nc_close(id), "close");
    // Forge the record count (big-endian int64 after the "CDF\5" magic) to 2^40 intervals:
    // the header then declares 6 TB of data in a file of a few hundred bytes.
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    const unsigned char numrecs[8] = {0, 0, 1, 0, 0, 0, 0, 0};
    file.seekp(4);
    file.write(reinterpret_cast<const char*>(numrecs), 8);
    file.close();
    ASSERT_LT(std::filesystem::file_size(path), 4096u);
    expectReadError<ValueError>(path, "the file is truncated or its header is wrong");
}

/// A CDF-5 stack header with `intervals` intervals (written as fill values) whose
/// strata_format attribute then declares `nelems` (8 big-endian bytes) values instead of its
/// 11: a classic attribute is name (padded to 4 bytes), nc_type (4 bytes), then nelems.
void writeForgedAttributeLength(const std::filesystem::path& path, std::size_t intervals,
                                const std::string& nelems) {
    int id = -1;
    ncOk(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_DATA, &id), "create");
    defineStackHeader(id, intervals, 2);
    ncOk(nc_close(id), "close");
    std::string bytes = test::readFile(path);
    const auto at = bytes.find(std::string("strata_format\0\0\0", 16));
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(bytes.substr(at + 16 + 4, 8), std::string("\0\0\0\0\0\0\0\x0b", 8));
    bytes.replace(at + 16 + 4, 8, nelems);
    test::writeFile(path, bytes);
}

TEST(StackNetcdfBadInput, ForgedAttributeLengthInClassicFileIsRefusedBeforeLibnetcdfAllocates) {
    // libnetcdf allocates the length a classic header declares for an attribute before it
    // reads the bytes (4 GB here, for a file of a few hundred bytes); found by the
    // classic-format fuzz target. The reader walks the header first.
    TempDir dir("stacknc_bad");
    auto path = dir / "forged-attribute.nc";
    writeForgedAttributeLength(path, 4, std::string("\0\0\0\0\xff\xff\xff\xf0", 8));
    expectReadError<ParseError>(path, "the classic NetCDF header is damaged");
}

TEST(StackNetcdfBadInput, ForgedAttributeLengthPastTheEndOfALargeClassicFile) {
    // A file larger than the part of the header walk reads (4 MB): a length inside that
    // part proves nothing, one past the end of the file (256 MB here) does.
    TempDir dir("stacknc_bad");
    auto path = dir / "forged-large.nc";
    writeForgedAttributeLength(path, std::size_t(1) << 20, std::string("\0\0\0\0\x10\0\0\0", 8));
    ASSERT_GT(std::filesystem::file_size(path), 5u << 20); // 6 MB of fill values
    expectReadError<ParseError>(path, "the classic NetCDF header is damaged");
}

TEST(StackNetcdfBadInput, ForgedHugeDimensionsInNetcdf4File) {
    TempDir dir("stacknc_bad");
    auto path = dir / "forged4.nc";
    int id = -1;
    ncOk(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), "create");
    int old = 0;
    ncOk(nc_set_fill(id, NC_NOFILL, &old), "nofill");
    defineStackHeader(id, std::size_t(1) << 40, 1000);
    // Chunked storage is allocated only when written, so the file stays small.
    for (const char* name : {"material", "top"}) {
        int var = -1;
        ncOk(nc_inq_varid(id, name, &var), name);
        std::size_t chunk = 1 << 16;
        ncOk(nc_def_var_chunking(id, var, NC_CHUNKED, &chunk), "chunking");
    }
    ncOk(nc_close(id), "close");
    ASSERT_LT(std::filesystem::file_size(path), 1u << 20);
    expectReadError<ValueError>(path, "refusing to allocate");
}

} // namespace
} // namespace strata::io
