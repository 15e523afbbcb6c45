// QuadStack files: bit-exact round trips, what ncdump shows, and damaged or forged files,
// which must fail with a strata::Error naming the file (never a crash or a wrong model).

#include "strata/io/netcdf/QuadStackNetcdf.hpp"

#include "StackNetcdfTestUtil.hpp"
#include "algebra/RandomStacks.hpp"
#include "io/netcdf/QuadStackNetcdfCodec.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <sys/wait.h>
#include <unistd.h>

namespace strata::io {
namespace {
using namespace testutil;
using quadstack::BuildOptions;
using quadstack::QuadStack;
using test::TempDir;

StackGrid layered(std::uint32_t nx, std::uint32_t ny) {
    test::LayeredSpec spec;
    spec.nx = nx, spec.ny = ny, spec.nz = 60, spec.layers = 8, spec.lenses = 5, spec.seed = 3;
    return buildStacks(test::makeLayeredVolume(spec));
}

/// Write, read back and compare; returns the file size in bytes.
std::uintmax_t expectRoundTrip(const QuadStack& qs, const std::filesystem::path& path,
                               const QuadStackNetcdfWriteOptions& options = {}) {
    writeQuadStackNetcdf(qs, path, options);
    EXPECT_TRUE(isQuadStackNetcdf(path));
    EXPECT_FALSE(isStackNetcdf(path));
    const QuadStack back = readQuadStackNetcdf(path);
    EXPECT_EQ(back, qs);
    return std::filesystem::file_size(path);
}

/// Expect readQuadStackNetcdf(path) to throw an E whose message starts with the file name and
/// contains `fragment`.
template <class E>
void expectQsError(const std::filesystem::path& path, const std::string& fragment) {
    try {
        (void)readQuadStackNetcdf(path);
        ADD_FAILURE() << "reading " << path << " did not throw";
    } catch (const E& e) {
        const std::string message = e.what();
        EXPECT_TRUE(message.starts_with(path.string() + ": ")) << message;
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "expected '" << fragment << "' in: " << message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type for " << path << ": " << e.what();
    }
}

/// Open a file for edits and find a group of it with the C API.
struct GroupEdit {
    int file = -1, group = -1;
    GroupEdit(const std::filesystem::path& path, const char* name) {
        ncOk(nc_open(path.c_str(), NC_WRITE, &file), "open " + path.string());
        ncOk(nc_inq_grp_ncid(file, name, &group), std::string("group ") + name);
    }
    ~GroupEdit() { nc_close(file); }
    GroupEdit(const GroupEdit&) = delete;
    GroupEdit& operator=(const GroupEdit&) = delete;
    template <class T> void put(const char* var, std::size_t index, T value) const {
        int v = -1;
        ncOk(nc_inq_varid(group, var, &v), std::string("find ") + var);
        ncOk(nc_put_var1(group, v, &index, &value), std::string("write ") + var);
    }
};

/// A small valid QuadStack file (random stacks with flags) for the damage tests.
struct ValidFile {
    TempDir dir{"qsnc_bad"};
    QuadStack qs;
    std::filesystem::path path = dir / "valid.qs.nc";
    ValidFile() {
        test::RandomStacksSpec r;
        r.nx = 9, r.ny = 7, r.flags = true, r.seed = 11;
        qs = quadstack::buildQuadStack(test::randomStacks(r));
        writeQuadStackNetcdf(qs, path);
    }
    /// A copy to damage.
    std::filesystem::path copy(const std::string& name) const {
        auto out = dir / name;
        std::filesystem::copy_file(path, out, std::filesystem::copy_options::overwrite_existing);
        return out;
    }
};

TEST(QuadStackNetcdf, LayeredModelRoundTrip) {
    TempDir dir("qsnc");
    const StackGrid g = layered(37, 23);
    const QuadStack qs = quadstack::buildQuadStack(g);
    ASSERT_TRUE(qs.voxelSource());
    const auto qsBytes = expectRoundTrip(qs, dir / "layered.qs.nc");
    writeStackNetcdf(g, dir / "layered.nc");
    std::cout << "layered 37 x 23, " << g.intervalCount() << " intervals: QuadStack file "
              << qsBytes << " bytes (" << qs.memoryUsage().totalBytes()
              << " in memory), stack file " << std::filesystem::file_size(dir / "layered.nc")
              << " bytes\n";
    EXPECT_EQ(readQuadStackNetcdf(dir / "layered.qs.nc").toStackGrid(), g);
    EXPECT_FALSE(isQuadStackNetcdf(dir / "layered.nc"));
}

TEST(QuadStackNetcdf, RandomStacksWithFlagsRoundTrip) {
    TempDir dir("qsnc");
    for (std::uint64_t seed = 1; seed <= 4; ++seed)
        for (std::uint32_t block : {1u, 3u, 8u}) {
            test::RandomStacksSpec r;
            r.nx = 5 + std::uint32_t(seed), r.ny = 3 + std::uint32_t(seed % 3);
            r.materials = std::uint32_t(1 + seed % 3);
            r.maxIntervals = 7, r.seed = seed, r.flags = true;
            BuildOptions o;
            o.blockSize = block;
            const QuadStack qs = quadstack::buildQuadStack(test::randomStacks(r), o);
            ASSERT_FALSE(qs.cellFlags().empty());
            expectRoundTrip(qs, dir / "random.qs.nc");
        }
}

/// Number of heightfields of `qs` stored in `mode`.
std::uint32_t modeCount(const QuadStack& qs, quadstack::HeightMode mode) {
    std::uint32_t n = 0;
    for (std::uint32_t h = 0; h < qs.heightfields().size(); ++h) n += qs.heightfields().mode(h) == mode;
    return n;
}

TEST(QuadStackNetcdf, BothHeightModesRoundTrip) {
    TempDir dir("qsnc");
    // From voxels: every heightfield on the voxel grid.
    const QuadStack voxels = quadstack::buildQuadStack(layered(19, 13));
    ASSERT_GT(voxels.heightfields().size(), 0u);
    EXPECT_EQ(modeCount(voxels, quadstack::HeightMode::Grid), voxels.heightfields().size());
    expectRoundTrip(voxels, dir / "grid.qs.nc");
    // Tops on no decimal grid: float bits (with and without a vertical step to try).
    for (double stepM : {0.0, 0.25}) {
        test::RandomStacksSpec r;
        r.nx = 11, r.ny = 6, r.dzM = 0.3713, r.seed = 7;
        BuildOptions o;
        o.stepM = stepM;
        const QuadStack floats = quadstack::buildQuadStack(test::randomStacks(r), o);
        EXPECT_GT(modeCount(floats, quadstack::HeightMode::FloatBits), 0u) << stepM;
        expectRoundTrip(floats, dir / "floats.qs.nc");
    }
    // Quantised to a quantum: on its grid again.
    test::RandomStacksSpec r;
    r.nx = 9, r.ny = 8, r.dzM = 0.3713, r.seed = 8;
    BuildOptions o;
    o.quantumM = 0.25;
    const QuadStack quantised = quadstack::buildQuadStack(test::randomStacks(r), o);
    EXPECT_GT(modeCount(quantised, quadstack::HeightMode::Grid), 0u);
    expectRoundTrip(quantised, dir / "quantum.qs.nc");
}

TEST(QuadStackNetcdf, ProgressReachesOne) {
    // The QuadStack writer counts its progress with the stack writer's counter.
    TempDir dir("qsnc");
    const QuadStack qs = quadstack::buildQuadStack(layered(9, 7));
    expectWriteProgress([&](ProgressFn progress) {
        QuadStackNetcdfWriteOptions options;
        options.progress = std::move(progress);
        writeQuadStackNetcdf(qs, dir / "p.qs.nc", options);
    });
}

TEST(QuadStackNetcdf, SingleCellAndNoSrsRoundTrip) {
    TempDir dir("qsnc");
    test::RandomStacksSpec r;
    r.nx = 1, r.ny = 1, r.maxIntervals = 9, r.seed = 5;
    expectRoundTrip(quadstack::buildQuadStack(test::randomStacks(r)), dir / "one.qs.nc");
    r.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 1, 1, ""};
    expectRoundTrip(quadstack::buildQuadStack(test::randomStacks(r)), dir / "one_nosrs.qs.nc");
    // A cell without intervals: a tree with a single, empty node.
    StackBuildSpec spec;
    spec.grid = {0, 0, 1, 1, 1, 1, ""};
    const StackGrid empty = buildStackGrid(spec, [](std::uint64_t, StackSink&) {});
    expectRoundTrip(quadstack::buildQuadStack(empty), dir / "empty_stack.qs.nc");
}

TEST(QuadStackNetcdf, GridWithoutCellsIsRefused) {
    TempDir dir("qsnc");
    const auto path = dir / "none.qs.nc";
    try {
        writeQuadStackNetcdf(QuadStack{}, path);
        ADD_FAILURE() << "a QuadStack without cells was written";
    } catch (const ValueError& e) {
        const std::string message = e.what();
        EXPECT_TRUE(message.starts_with(path.string() + ": cannot write QuadStack")) << message;
        EXPECT_NE(message.find("no cells"), std::string::npos) << message;
    }
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(QuadStackNetcdf, OrderTheFileLeavesImplicitIsRequired) {
    TempDir dir("qsnc");
    test::RandomStacksSpec r;
    r.nx = 1, r.ny = 1, r.maxIntervals = 9, r.seed = 5;
    const QuadStack built = quadstack::buildQuadStack(test::randomStacks(r));
    ASSERT_GE(built.entryHeightfields().size(), 2u);
    // The same single-cell stack with its heightfields numbered top first: valid in memory,
    // but not in the order the file implies.
    std::vector<std::uint32_t> reversed(built.entryHeightfields().rbegin(),
                                        built.entryHeightfields().rend());
    const QuadStack qs(built.grid(), built.zBase(), built.materials(),
                       {built.nodes().begin(), built.nodes().end()},
                       {built.entryMaterials().begin(), built.entryMaterials().end()}, reversed,
                       {built.heightfieldOwners().begin(), built.heightfieldOwners().end()},
                       built.heightfields());
    qs.validate();
    try {
        writeQuadStackNetcdf(qs, dir / "order.qs.nc");
        ADD_FAILURE() << "written";
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write QuadStack NetCDF: QuadStack file form: "
                                             "entry 0: heightfields not numbered"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "order.qs.nc"));
}

TEST(QuadStackNetcdf, QuantisedBuildRoundTrip) {
    TempDir dir("qsnc");
    StackBuildSpec spec;
    spec.grid = {0, 0, 10, 10, 21, 17, "EPSG:28992"};
    spec.materials.add({"a", "", Rgb{1, 2, 3}});
    spec.materials.add({"b", "", std::nullopt});
    const StackGrid g = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        const double x = double(c % 21), y = double(c / 21);
        s.push(1, float(3.0 + std::sin(x * 0.3) + 0.01 * y));
        s.push(2, float(7.0 + 0.5 * std::cos(y * 0.2) * std::sqrt(x + 1.0)));
    });
    for (double q : {0.01, 0.5}) {
        BuildOptions o;
        o.quantumM = q;
        expectRoundTrip(quadstack::buildQuadStack(g, o), dir / "quantised.qs.nc");
    }
}

TEST(QuadStackNetcdf, DeterministicBytesAndDeflateLevels) {
    ValidFile f;
    writeQuadStackNetcdf(f.qs, f.dir / "again.qs.nc");
    EXPECT_EQ(test::readFile(f.path), test::readFile(f.dir / "again.qs.nc"));
    QuadStackNetcdfWriteOptions o;
    o.deflateLevel = 0;
    const auto raw = expectRoundTrip(f.qs, f.dir / "raw.qs.nc", o);
    EXPECT_GT(raw, std::filesystem::file_size(f.path));
    o.deflateLevel = 10;
    EXPECT_THROW(writeQuadStackNetcdf(f.qs, f.dir / "bad.qs.nc", o), ValueError);
}

TEST(QuadStackNetcdf, NcdumpShowsTheLayout) {
    if (!haveProgram("ncdump")) GTEST_SKIP() << "ncdump not on PATH (install netcdf-bin)";
    ValidFile f;
    int status = 0;
    const std::string cdl = runCommand("ncdump -h '" + f.path.string() + "'", status);
    ASSERT_EQ(status, 0) << cdl;
    for (const char* expected :
         {":strata_format = \"quadstack\"", ":strata_format_version = 2", "group: tree",
          "ubyte split(node)", "uint entry_count(node)", "group: gstacks",
          "ushort material(entry)", "uint heightfield_ref(entry)",
          "material:flag_values = 0US, 1US, 2US, 3US, 65535US",
          "material:flag_meanings = \"unknown m1 m2 m3 star_interval\"", "group: heightfields",
          "ubyte residuals(residual_byte)",
          "ubyte cell_flags(cell)", "material_name(material_table, material_name_strlen)"})
        EXPECT_NE(cdl.find(expected), std::string::npos) << expected << " not in:\n" << cdl;
    // The header's attributes stay on its own variables.
    EXPECT_EQ(cdl.find("x:flag_values"), std::string::npos) << cdl;
    EXPECT_GT(cdl.find("ubyte residuals(residual_byte)"), cdl.find("group: heightfields")) << cdl;
}

TEST(QuadStackNetcdf, StackFileIsNotAQuadStack) {
    TempDir dir("qsnc");
    writeStackNetcdf(patternGrid(4, 3), dir / "stack.nc");
    expectQsError<ParseError>(dir / "stack.nc", "not a Strata QuadStack file");
}

TEST(QuadStackNetcdfBadInput, TruncatedFile) {
    ValidFile f;
    const std::string bytes = test::readFile(f.path);
    for (std::size_t keep : {bytes.size() / 2, bytes.size() - 100, std::size_t(600)}) {
        const auto cut = f.dir / "cut.qs.nc";
        test::writeFile(cut, bytes.substr(0, keep));
        try {
            (void)readQuadStackNetcdf(cut);
            ADD_FAILURE() << "a file cut to " << keep << " bytes was read";
        } catch (const Error& e) {
            EXPECT_TRUE(std::string(e.what()).starts_with(cut.string() + ": ")) << e.what();
        }
        EXPECT_FALSE(isQuadStackNetcdf(cut));
    }
}

TEST(QuadStackNetcdfBadInput, DamagedDataIsAChecksumError) {
    ValidFile f;
    QuadStackNetcdfWriteOptions o;
    o.deflateLevel = 0; // the arrays stand in the file as they are in memory
    const auto path = f.dir / "raw.qs.nc";
    writeQuadStackNetcdf(f.qs, path, o);
    const std::string bytes = test::readFile(path);
    const auto residuals = qsnc::heightfieldResiduals(f.qs.heightfields());
    ASSERT_GE(residuals.size(), 32u);
    const std::string pattern(reinterpret_cast<const char*>(residuals.data()), 32);
    const auto at = bytes.find(pattern);
    ASSERT_NE(at, std::string::npos);
    std::string damaged = bytes;
    damaged[at + 20] = char(damaged[at + 20] ^ 0x04);
    test::writeFile(path, damaged);
    expectQsError<IoError>(path, "variable 'residuals': checksum error");
}

/// Outcomes of readInChild (not 0 or 1, which a sanitizer's abort also exits with).
enum ChildRead { kReadSame = 10, kReadError = 11, kReadWrong = 12 };

/// Read `path` in a child process: kReadSame if it reads as `expected`, kReadError if it throws
/// a strata::Error whose message starts with the file name, kReadWrong otherwise; a crash
/// shows as 128 + signal (or a sanitizer's exit code). The child
/// keeps HDF5's state after damaged metadata (free lists it cannot release at exit, reported
/// as leaks by ASan) out of the test process, and leaves by _exit so that exit handlers of the
/// library do not run on that state.
int readInChild(const std::filesystem::path& path, const QuadStack& expected) {
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        int code = kReadWrong;
        try {
            code = readQuadStackNetcdf(path) == expected ? kReadSame : kReadWrong;
        } catch (const Error& e) {
            code = std::string(e.what()).starts_with(path.string() + ": ") ? kReadError
                                                                           : kReadWrong;
        } catch (...) {
        }
        ::_exit(code);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// True if HDF5 itself crashes opening the file (nc_open and nc_close alone, in a child forked
/// from the same state as readInChild's): HDF5 1.10 frees uninitialised memory after failing to
/// decode some damaged group link tables (H5G__link_release_table; ncdump -h crashes the same
/// way under ASan), before any Strata code sees the file. The CLI's crash guard reports those;
/// the reader cannot.
bool openCrashesHdf5(const std::filesystem::path& path) {
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        int id = -1;
        if (nc_open(path.c_str(), NC_NOWRITE, &id) == NC_NOERR) nc_close(id);
        ::_exit(kReadSame);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return !WIFEXITED(status) || WEXITSTATUS(status) != kReadSame;
}

TEST(QuadStackNetcdfBadInput, OverwrittenBytes) {
    ValidFile f;
    const std::string bytes = test::readFile(f.path);
    int failures = 0;
    for (std::size_t k = 1; k < 32; ++k) {
        std::string damaged = bytes;
        const std::size_t at = bytes.size() * k / 32;
        for (std::size_t b = at; b < std::min(at + 48, damaged.size()); ++b)
            damaged[b] = char(damaged[b] ^ 0x5A);
        const auto path = f.dir / ("damaged" + std::to_string(k) + ".qs.nc");
        test::writeFile(path, damaged);
        // Bytes HDF5 does not use may change unnoticed: the model must still be the same.
        const int result = readInChild(path, f.qs);
        if (result != kReadSame && result != kReadError && result != kReadWrong &&
            openCrashesHdf5(path)) {
            std::cout << "damage at byte " << at << " crashes HDF5's nc_open itself\n";
            continue;
        }
        EXPECT_TRUE(result == kReadSame || result == kReadError)
            << "damage at byte " << at << ": " << result;
        failures += result == kReadError;
    }
    EXPECT_GT(failures, 0);
}

/// Replace heightfields/residuals by `bytes` (of any length) of netCDF type `type` with the C API.
void replaceResiduals(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes,
                      nc_type type = NC_UBYTE) {
    GroupEdit e(path, "heightfields");
    int var = -1, dim = -1;
    ncOk(nc_inq_varid(e.group, "residuals", &var), "residuals");
    ncOk(nc_rename_var(e.group, var, "residuals_old"), "rename");
    ncOk(nc_inq_dimid(e.group, "residual_byte", &dim), "residual_byte");
    ncOk(nc_rename_dim(e.group, dim, "residual_byte_old"), "rename dim");
    ncOk(nc_def_dim(e.group, "residual_byte", bytes.size(), &dim), "define dim");
    ncOk(nc_def_var(e.group, "residuals", type, 1, &dim, &var), "define");
    ncOk(nc_put_var(e.group, var, bytes.data()), "write");
}

TEST(QuadStackNetcdfBadInput, ForgedValues) {
    ValidFile f;
    ASSERT_GT(f.qs.nodes().size(), 1u);
    {
        // The root made a leaf: its children belong to no node.
        auto path = f.copy("orphans.qs.nc");
        GroupEdit(path, "tree").put<std::uint8_t>("split", 0, 0);
        expectQsError<ValueError>(path, "node 1: not the child of any node");
    }
    {
        // A lone root of 2 x 2 cells that splits: its children lie beyond the node table.
        const qsnc::CompactTree tree{{1}, {0}, {}};
        EXPECT_THROW(
            {
                try {
                    (void)qsnc::expandTree(2, 2, tree, 0);
                } catch (const ValueError& e) {
                    EXPECT_NE(std::string(e.what()).find("node 0: children beyond the node table"),
                              std::string::npos)
                        << e.what();
                    throw;
                }
            },
            ValueError);
    }
    {
        auto path = f.copy("flag.qs.nc");
        GroupEdit(path, "tree").put<std::uint8_t>("split", 0, 2);
        expectQsError<ValueError>(path, "node 0: split flag 2");
    }
    {
        auto path = f.copy("count.qs.nc");
        GroupEdit(path, "tree").put<std::uint32_t>("entry_count", 0, 0xFFFFFFF0u);
        expectQsError<ValueError>(path, "node 0: entries beyond the entry table");
    }
    {
        auto path = f.copy("hf.qs.nc");
        GroupEdit(path, "gstacks").put<std::uint32_t>("heightfield_ref", 0, 1000000);
        expectQsError<ValueError>(path, "beyond the entries of the node's ancestors");
    }
    {
        auto path = f.copy("material.qs.nc");
        GroupEdit(path, "gstacks").put<std::uint16_t>("material", 0, 999);
        expectQsError<ValueError>(path, "not in the table");
    }
    const auto residuals = qsnc::heightfieldResiduals(f.qs.heightfields());
    const auto forged = [&](const std::string& name, const std::vector<std::uint8_t>& bytes,
                            const std::string& fragment) {
        auto path = f.copy(name);
        replaceResiduals(path, bytes);
        expectQsError<ValueError>(path, fragment);
    };
    {
        // The rewrite alone changes nothing.
        auto path = f.copy("same.qs.nc");
        replaceResiduals(path, residuals);
        EXPECT_EQ(readQuadStackNetcdf(path), f.qs);
    }
    forged("short.qs.nc", {residuals.begin(), residuals.end() - 1}, "residual");
    auto longer = residuals;
    longer.push_back(0);
    forged("long.qs.nc", longer, "1 residual bytes after the last heightfield");
    forged("header.qs.nc", {residuals.begin(), residuals.begin() + 5}, "lacks its 9-byte header");
    auto block = residuals;
    block[0] = 65;
    forged("block.qs.nc", block, "block size must be in 1 .. 64");
    auto mode = residuals;
    mode[9] = 7;
    forged("mode.qs.nc", mode, "heightfield 0: unknown mode 7");
    // The first value of heightfield 0 (predicted 0) made -2^62: no height of either mode.
    auto range = residuals;
    std::size_t first = 10;
    while (range[first] & 0x80) ++first;
    range.erase(range.begin() + 10, range.begin() + std::ptrdiff_t(first) + 1);
    const std::uint8_t huge[] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F};
    range.insert(range.begin() + 10, std::begin(huge), std::end(huge));
    forged("range.qs.nc", range, "heightfield 0: integer -4611686018427387904 at (0, 0)");
}

TEST(QuadStackNetcdfBadInput, ForgedAttributesAndTypes) {
    ValidFile f;
    {
        auto path = f.copy("version.qs.nc");
        EditFile e(path);
        // Version 1 (the pool's words as in memory) was never released and is not read.
        const int one = 1;
        ncOk(nc_put_att_int(e.id(), NC_GLOBAL, "strata_format_version", NC_INT, 1, &one), "v");
    }
    expectQsError<UnsupportedError>(f.dir / "version.qs.nc", "QuadStack format version 1");
    // Residuals of another type: the message gives both declarations.
    replaceResiduals(f.copy("type.qs.nc"), qsnc::heightfieldResiduals(f.qs.heightfields()),
                     NC_BYTE);
    expectQsError<ParseError>(f.dir / "type.qs.nc",
                              "group 'heightfields': variable 'residuals' is byte "
                              "residuals(residual_byte); expected ubyte residuals(residual_byte)");
}

/// A file with a valid root header (written by the C API here) and groups of the given sizes,
/// their variables defined but never written.
void forgeFile(const std::filesystem::path& path, std::size_t nodes, bool withGstacks) {
    int id = -1, dx = -1, dy = -1, dc = -1, var = -1;
    ncOk(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &id), "create");
    ncOk(nc_put_att_text(id, NC_GLOBAL, "strata_format", 9, "quadstack"), "format");
    const int version = 2;
    ncOk(nc_put_att_int(id, NC_GLOBAL, "strata_format_version", NC_INT, 1, &version), "version");
    for (const char* name : {"x0", "y0", "dx", "dy"}) {
        const double v = 1.0;
        ncOk(nc_put_att_double(id, NC_GLOBAL, name, NC_DOUBLE, 1, &v), name);
    }
    ncOk(nc_def_dim(id, "x", 2, &dx), "x");
    ncOk(nc_def_dim(id, "y", 2, &dy), "y");
    ncOk(nc_def_dim(id, "cell", 4, &dc), "cell");
    ncOk(nc_def_var(id, "z_base", NC_DOUBLE, 0, nullptr, &var), "z_base");
    int tree = -1, dn = -1;
    ncOk(nc_def_grp(id, "tree", &tree), "tree");
    ncOk(nc_def_dim(tree, "node", nodes, &dn), "node");
    ncOk(nc_def_var(tree, "split", NC_UBYTE, 1, &dn, &var), "split");
    ncOk(nc_def_var(tree, "entry_count", NC_UINT, 1, &dn, &var), "entry_count");
    if (withGstacks) {
        int g = -1, de = -1;
        ncOk(nc_def_grp(id, "gstacks", &g), "gstacks");
        ncOk(nc_def_dim(g, "entry", 4, &de), "entry");
        ncOk(nc_def_var(g, "material", NC_USHORT, 1, &de, &var), "material");
        ncOk(nc_def_var(g, "heightfield_ref", NC_UINT, 1, &de, &var), "heightfield_ref");
    }
    ncOk(nc_close(id), "close");
}

TEST(QuadStackNetcdfBadInput, ForgedHeaders) {
    TempDir dir("qsnc_bad");
    forgeFile(dir / "nogroup.qs.nc", 1, false);
    expectQsError<ParseError>(dir / "nogroup.qs.nc", "group 'gstacks' is missing");
    // Sizes the file cannot hold are refused before anything is allocated.
    forgeFile(dir / "huge.qs.nc", std::size_t(2) << 30, true);
    {
        int id = -1, g = -1, dr = -1, var = -1;
        ncOk(nc_open((dir / "huge.qs.nc").c_str(), NC_WRITE, &id), "open");
        ncOk(nc_def_grp(id, "heightfields", &g), "heightfields");
        ncOk(nc_def_dim(g, "residual_byte", std::size_t(1) << 40, &dr), "residual_byte");
        ncOk(nc_def_var(g, "residuals", NC_UBYTE, 1, &dr, &var), "residuals");
        ncOk(nc_close(id), "close");
    }
    expectQsError<ValueError>(dir / "huge.qs.nc", "QuadStack arrays");
}

} // namespace
} // namespace strata::io
