// Stack files avoid HDF5 1.10's fragile paths: names as char arrays, a Fletcher32 checksum on
// every array (so damage is an error, not data), files with variable-length strings still
// read, and forged string sizes are refused before anything is allocated.

#include "StackNetcdfTestUtil.hpp"
#include "support/TempDir.hpp"

#include <cstring>

namespace strata::io {
namespace {
using namespace testutil;
using test::TempDir;

TEST(StackNetcdfReliability, namesAreCharArraysAndEveryArrayIsChecksummed) {
    TempDir dir("stacknc_rel");
    writeStackNetcdf(patternGrid(4, 3), dir / "a.nc");
    EditFile f(dir / "a.nc");
    for (const char* name : {"material_name", "material_code"}) {
        nc_type t = NC_NAT;
        int ndims = 0;
        ncOk(nc_inq_var(f.id(), f.var(name), nullptr, &t, &ndims, nullptr, nullptr), name);
        EXPECT_EQ(t, NC_CHAR) << name;
        EXPECT_EQ(ndims, 2) << name;
    }
    int nvars = 0;
    ncOk(nc_inq_nvars(f.id(), &nvars), "nvars");
    int checked = 0;
    for (int v = 0; v < nvars; ++v) {
        char name[NC_MAX_NAME + 1] = {};
        int ndims = 0, fletcher = 0;
        ncOk(nc_inq_var(f.id(), v, name, nullptr, &ndims, nullptr, nullptr), "inq");
        ncOk(nc_inq_var_fletcher32(f.id(), v, &fletcher), "fletcher32");
        // Scalars (z_base, crs) cannot carry an HDF5 filter; every array must.
        if (ndims > 0) {
            EXPECT_TRUE(fletcher) << name << " has no checksum";
            ++checked;
        }
    }
    EXPECT_GE(checked, 10);
}

/// A whole stack file of format version 1 written straight with the netCDF C API, names and
/// codes as variable-length strings, as Strata wrote them before the switch to char arrays.
void writeVlenStackFile(const std::filesystem::path& path) {
    int nc = -1;
    ncOk(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc), "create");
    auto text = [&](int var, const char* name, const std::string& value) {
        ncOk(nc_put_att_text(nc, var, name, value.size(), value.c_str()), name);
    };
    auto number = [&](const char* name, double value) {
        ncOk(nc_put_att_double(nc, NC_GLOBAL, name, NC_DOUBLE, 1, &value), name);
    };
    text(NC_GLOBAL, "strata_format", "sbrt-stacks");
    const int version = 1;
    ncOk(nc_put_att_int(nc, NC_GLOBAL, "strata_format_version", NC_INT, 1, &version), "version");
    number("x0", 1000.0);
    number("y0", 2000.0);
    number("dx", 10.0);
    number("dy", 10.0);
    int dx, dy, dc, di, dm, drgb;
    ncOk(nc_def_dim(nc, "x", 2, &dx), "x");
    ncOk(nc_def_dim(nc, "y", 1, &dy), "y");
    ncOk(nc_def_dim(nc, "cell", 2, &dc), "cell");
    ncOk(nc_def_dim(nc, "interval", 3, &di), "interval");
    ncOk(nc_def_dim(nc, "material_table", 3, &dm), "material_table");
    ncOk(nc_def_dim(nc, "rgb", 3, &drgb), "rgb");
    auto var = [&](const char* name, nc_type t, std::vector<int> dims) {
        int v = -1;
        ncOk(nc_def_var(nc, name, t, int(dims.size()), dims.data(), &v), name);
        return v;
    };
    int vx = var("x", NC_DOUBLE, {dx}), vy = var("y", NC_DOUBLE, {dy});
    int vz = var("z_base", NC_DOUBLE, {});
    int vsize = var("stack_size", NC_INT, {dc});
    text(vsize, "sample_dimension", "interval");
    int vmat = var("material", NC_USHORT, {di}), vtop = var("top", NC_FLOAT, {di});
    int vid = var("material_id", NC_USHORT, {dm});
    int vname = var("material_name", NC_STRING, {dm});
    int vcode = var("material_code", NC_STRING, {dm});
    int vcol = var("material_color", NC_UBYTE, {dm, drgb});
    int vhas = var("material_has_color", NC_BYTE, {dm});
    ncOk(nc_enddef(nc), "enddef");
    const double xs[2] = {1005, 1015}, ys[1] = {2005}, z = -20;
    const int sizes[2] = {2, 1};
    const unsigned short mats[3] = {1, 2, 2}, ids[3] = {0, 1, 2};
    const float tops[3] = {1.5f, 4.0f, 2.25f};
    const char* names[3] = {"unknown", "fijn zand, grijs", "klei \xc3\xa9"};
    const char* codes[3] = {"", "ZF", "K"};
    const unsigned char colours[9] = {0, 0, 0, 250, 220, 0, 0, 0, 0};
    const signed char has[3] = {0, 1, 0};
    ncOk(nc_put_var_double(nc, vx, xs), "x");
    ncOk(nc_put_var_double(nc, vy, ys), "y");
    ncOk(nc_put_var_double(nc, vz, &z), "z_base");
    ncOk(nc_put_var_int(nc, vsize, sizes), "stack_size");
    ncOk(nc_put_var_ushort(nc, vmat, mats), "material");
    ncOk(nc_put_var_float(nc, vtop, tops), "top");
    ncOk(nc_put_var_ushort(nc, vid, ids), "material_id");
    ncOk(nc_put_var_string(nc, vname, names), "material_name");
    ncOk(nc_put_var_string(nc, vcode, codes), "material_code");
    ncOk(nc_put_var_uchar(nc, vcol, colours), "material_color");
    ncOk(nc_put_var_schar(nc, vhas, has), "material_has_color");
    ncOk(nc_close(nc), "close");
}

TEST(StackNetcdfReliability, filesWithVariableLengthStringsStillRead) {
    TempDir dir("stacknc_rel");
    writeVlenStackFile(dir / "old.nc");
    auto g = readStackNetcdf(dir / "old.nc");
    ASSERT_EQ(g.materials().size(), 3u);
    EXPECT_EQ(g.materials().entries()[1].name, "fijn zand, grijs");
    EXPECT_EQ(g.materials().entries()[1].code, "ZF");
    EXPECT_EQ(g.materials().entries()[2].name, "klei \xc3\xa9");
    EXPECT_EQ(g.materials().entries()[2].code, "K");
    EXPECT_EQ(g.intervalCount(), 3u);
    EXPECT_EQ(g.stack(0).size(), 2u);
    // And written again, the same model comes back from the char arrays.
    writeStackNetcdf(g, dir / "new.nc");
    EXPECT_EQ(readStackNetcdf(dir / "new.nc"), g);
}

TEST(StackNetcdfReliability, namesOfEveryLengthRoundTrip) {
    TempDir dir("stacknc_rel");
    MaterialTable t;
    t.add({"", "", std::nullopt});                     // empty name and code
    t.add({std::string(300, 'x'), "c", std::nullopt}); // longer than the others
    t.add({"zand \xe2\x80\x93 grof", "AGS:ZG", Rgb{1, 2, 3}});
    StackGridBuilder b(smallGrid(2, 1), 0.0, t);
    b.appendStack(std::vector<MaterialId>{1, 3}, std::vector<float>{1.0f, 2.0f});
    b.appendStack(std::vector<MaterialId>{2}, std::vector<float>{5.0f});
    auto g = b.finish();
    writeStackNetcdf(g, dir / "names.nc");
    EXPECT_EQ(readStackNetcdf(dir / "names.nc"), g);
}

TEST(StackNetcdfReliability, damagedDataIsAChecksumErrorNamingTheVariable) {
    TempDir dir("stacknc_rel");
    auto g = patternGrid(6, 5);
    StackNetcdfWriteOptions o;
    o.deflateLevel = 0; // the tops stand in the file as they are in memory
    writeStackNetcdf(g, dir / "a.nc", o);
    std::string bytes = test::readFile(dir / "a.nc");
    std::string tops(reinterpret_cast<const char*>(g.tops().data()), 8 * sizeof(float));
    auto at = bytes.find(tops);
    ASSERT_NE(at, std::string::npos);
    bytes[at + 5] = char(bytes[at + 5] ^ 0x10);
    test::writeFile(dir / "a.nc", bytes);
    expectReadError<IoError>(dir / "a.nc", "variable 'top': checksum error");
}

TEST(StackNetcdfReliability, forgedStringLengthIsRefusedBeforeAllocating) {
    TempDir dir("stacknc_rel");
    writeStackNetcdf(patternGrid(2, 2), dir / "a.nc");
    // Rebuilt from CDL with a string length of 2^31 - 1 bytes: no data is stored for it (chunked,
    // unwritten), so only the declared size says how much the reader would allocate.
    int status = 0;
    // The header and the coordinates only (the reader checks x and y against the grid).
    std::string cdl = runCommand("ncdump -v x,y '" + (dir / "a.nc").string() + "'", status);
    ASSERT_EQ(status, 0) << cdl;
    auto at = cdl.find("material_name_strlen = ");
    ASSERT_NE(at, std::string::npos) << cdl;
    auto end = cdl.find(' ', at + 23);
    cdl.replace(at, end - at, "material_name_strlen = 2147483647");
    test::writeFile(dir / "forged.cdl", cdl);
    auto log = runCommand("ncgen -k nc4 -o '" + (dir / "forged.nc").string() + "' '" +
                              (dir / "forged.cdl").string() + "'",
                          status);
    ASSERT_EQ(status, 0) << log;
    expectReadError<Error>(dir / "forged.nc", "variable 'material_name' declares");
}

/// The file rebuilt through CDL with `from` replaced by `to` in its text (ncdump, ncgen).
std::filesystem::path editedCopy(const std::filesystem::path& path, const std::string& from,
                                 const std::string& to, const std::string& name) {
    int status = 0;
    std::string cdl = runCommand("ncdump '" + path.string() + "'", status);
    EXPECT_EQ(status, 0) << cdl;
    auto at = cdl.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) cdl.replace(at, from.size(), to);
    auto out = path.parent_path() / name;
    test::writeFile(out.string() + ".cdl", cdl);
    auto log = runCommand("ncgen -k nc4 -o '" + out.string() + "' '" + out.string() + ".cdl'",
                          status);
    EXPECT_EQ(status, 0) << log;
    return out;
}

TEST(StackNetcdfReliability, dimensionLengthsAreCheckedBeforeReading) {
    TempDir dir("stacknc_rel");
    writeStackNetcdf(patternGrid(3, 2), dir / "a.nc");
    // nc_get_var fills as many values as the variable holds: a longer rgb dimension once
    // wrote past the colour buffer (SIGSEGV on a forged file).
    expectReadError<ParseError>(editedCopy(dir / "a.nc", "rgb = 3 ;", "rgb = 1000 ;", "rgb.nc"),
                                "dimension 'rgb' has length 1000; expected 3");
    // The CF coordinates must agree with the grid the global attributes give.
    expectReadError<ValueError>(editedCopy(dir / "a.nc", " x = 155005.25,", " x = 155006.25,",
                                           "x.nc"),
                                "variable 'x'[0] is 155006.25");
}

} // namespace
} // namespace strata::io
