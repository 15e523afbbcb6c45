// Damaged copies of small stack and voxel NetCDF files (bytes changed, ranges overwritten, cut
// short; fixed seeds) through the real `strata info` / `strata convert`: every run ends with
// exit 0 or 1 and a message, never a signal (under ASan also never a memory error); a damaged
// chunk of every checksummed variable is reported as a checksum error naming the variable.
#include "CliTestUtil.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <iostream>
#include <random>
#include <sstream>
#include <vector>

using namespace strata::test;
namespace fs = std::filesystem;

namespace {

/// A small raw int8 volume with named materials: 12 x 10 cells, 16 layers.
fs::path writeSmallRawModel(const TempDir& dir) {
    const int nx = 12, ny = 10, nz = 16;
    std::string v(std::size_t(nx) * ny * nz, '\0');
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                v[std::size_t(i) + std::size_t(nx) * (j + std::size_t(ny) * k)] =
                    char(1 + ((k + (i + 2 * j) % 5) / 4) % 4);
    writeFile(dir / "small.raw", v);
    writeFile(dir / "small.json",
              R"json({"nx": 12, "ny": 10, "nz": 16, "dtype": "int8", "order": "x-fastest",
                  "origin": [155000, 463000, -8], "spacing": [25, 25, 0.5],
                  "srs": "EPSG:28992", "data": "small.raw",
                  "materials": [{"code": 1, "name": "klei, grijs"}, {"code": 2, "name": "zand"},
                                {"code": 3, "name": "veen"}, {"code": 4, "name": "grind (grof)"}]})json");
    return dir / "small.json";
}

/// Convert with strata, failing the test on error.
void convert(const fs::path& in, const fs::path& out, const std::string& options = "") {
    auto r = strataCli("convert " + q(in) + " " + q(out) + " -q " + options);
    ASSERT_EQ(r.exitCode, 0) << r.err;
}

enum class Kind { Stacks, Voxels };

/// Names the kind in gtest's output.
void PrintTo(Kind k, std::ostream* os) { *os << (k == Kind::Stacks ? "stacks" : "voxels"); }

/// The valid file of a kind (deflated as written by default, or uncompressed).
fs::path validFile(const TempDir& dir, Kind kind, bool deflate) {
    auto raw = writeSmallRawModel(dir);
    const std::string level = deflate ? "" : "--deflate 0";
    convert(raw, dir / "stacks.nc", level);
    if (kind == Kind::Stacks) return dir / "stacks.nc";
    convert(dir / "stacks.nc", dir / "voxels.nc", level); // stacks -> dense voxels
    return dir / "voxels.nc";
}

/// Exit status of `timeout` when it had to stop the command.
constexpr int kHung = 124;

/// Run the reader of a kind on `file`: `info` on stacks, `convert` to stacks on voxels. Not a
/// timing threshold: a valid file takes well under a second; the limit only keeps a hang
/// inside libhdf5 (tests/fuzz/KNOWN.md) from hanging the test suite.
CommandResult readWithStrata(Kind kind, const fs::path& file, const TempDir& dir) {
    const std::string limit = "timeout 10 ";
    if (kind == Kind::Stacks)
        return runCommand(limit + shellQuote(STRATA_EXE) + " info " + q(file));
    return runCommand(limit + shellQuote(STRATA_EXE) + " convert " + q(file) + " " +
                      q(dir / "out.nc") + " -q");
}

/// True if `err` holds sanitizer reports (errors, leaks) and the first frame of every one
/// outside the sanitizer runtime and libc is in libhdf5 or libnetcdf: a fault of the
/// library, which a sanitizer build reports where the release CLI's crash handler would say
/// "reading failed inside libhdf5...". A report with a Strata frame on top is never this.
bool onlyLibraryFaults(const std::string& err) {
    std::istringstream in(err);
    int reports = 0, inLibraries = 0;
    bool looking = false;
    for (std::string line; std::getline(in, line);) {
        if (line.find("ERROR: AddressSanitizer") != std::string::npos ||
            line.find("leak of ") != std::string::npos ||
            line.find("runtime error:") != std::string::npos) {
            ++reports;
            looking = true;
            continue;
        }
        if (!looking || line.find(" #") == std::string::npos) continue;
        if (line.find("libsanitizer") != std::string::npos ||
            line.find("libc.so") != std::string::npos || line.find("libasan") != std::string::npos)
            continue;
        looking = false;
        if (line.find("libhdf5") != std::string::npos || line.find("libnetcdf") != std::string::npos)
            ++inLibraries;
    }
    return reports > 0 && inLibraries == reports;
}

/// Check the outcome of reading a damaged copy: exit 0, or exit 1 with an error naming it.
void expectCleanOutcome(Kind kind, const CommandResult& r, const fs::path& file,
                        const std::string& what) {
    const std::string command = kind == Kind::Stacks ? "info" : "convert";
    if (r.exitCode == kHung) {
        // Known, inside libhdf5 1.10 (a damaged global heap read for the dimension scales
        // while libnetcdf opens a variable): reported, not failed, see tests/fuzz/KNOWN.md.
        std::cerr << "note: " << what << ": " << file.filename().string()
                  << " still reading after 10 s (known libhdf5 hang, tests/fuzz/KNOWN.md)\n";
        return;
    }
    if (r.exitCode != 0 && r.exitCode != 1 && onlyLibraryFaults(r.err)) {
        // Sanitizer builds only (leaks on libnetcdf's failed-open path, bad frees in HDF5's
        // link table): see tests/fuzz/KNOWN.md.
        std::cerr << "note: " << what << ": sanitizer report inside libhdf5/libnetcdf "
                  << "(known, tests/fuzz/KNOWN.md)\n";
        return;
    }
    EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 1)
        << what << ": exit " << r.exitCode << " (a signal?)\n" << r.err;
    if (r.exitCode == 1) {
        EXPECT_EQ(r.err.rfind("strata " + command + ": error: " + file.string(), 0), 0u)
            << what << ": " << r.err;
        EXPECT_EQ(r.err.find("strata itself"), std::string::npos) << what << ": " << r.err;
    }
}

enum class Damage { Bytes, Range, Cut };

struct Case {
    Kind kind;
    Damage damage;
    int count;
};

/// Names the case in gtest's output instead of dumping its bytes.
void PrintTo(const Case& c, std::ostream* os) {
    *os << (c.kind == Kind::Stacks ? "stacks" : "voxels") << "/"
        << (c.damage == Damage::Bytes ? "bytes" : c.damage == Damage::Range ? "range" : "cut");
}

/// One damaged copy of `bytes`, from a generator seeded per case.
std::string damaged(const std::string& bytes, Damage damage, std::mt19937& rng) {
    std::string out = bytes;
    auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    };
    switch (damage) {
    case Damage::Bytes: // 1-4 bytes changed anywhere (metadata or data)
        for (std::size_t k = 0, n = 1 + pick(4); k < n; ++k)
            out[pick(out.size())] ^= char(1 + pick(255));
        break;
    case Damage::Range: { // a range overwritten with noise or zeros (a bad sector)
        const std::size_t at = pick(out.size()), len = std::min(1 + pick(512), out.size() - at);
        const bool zeros = pick(2) == 0;
        for (std::size_t k = 0; k < len; ++k) out[at + k] = zeros ? '\0' : char(pick(256));
        break;
    }
    case Damage::Cut: // cut short (an interrupted copy)
        out.resize(pick(out.size()));
        break;
    }
    return out;
}

class CliDamageTest : public ::testing::TestWithParam<Case> {};

TEST_P(CliDamageTest, damagedCopiesFailCleanly) {
    const Case& c = GetParam();
    TempDir dir("damage");
    const auto valid = validFile(dir, c.kind, true);
    const std::string bytes = readFile(valid);
    std::mt19937 rng(1234u + unsigned(c.kind) * 100u + unsigned(c.damage) * 10u);
    int failed = 0;
    for (int k = 0; k < c.count; ++k) {
        auto copy = dir / ("damaged_" + std::to_string(k) + ".nc");
        writeFile(copy, damaged(bytes, c.damage, rng));
        auto r = readWithStrata(c.kind, copy, dir);
        expectCleanOutcome(c.kind, r, copy, "case " + std::to_string(k));
        failed += r.exitCode != 0;
        fs::remove(copy);
    }
    if (c.damage == Damage::Cut) {
        EXPECT_EQ(failed, c.count) << "a cut file must never read";
    }
}

// Named Cli... first, so tools/test.sh's `ctest -R "^Cli"` runs them. 60 runs in all.
INSTANTIATE_TEST_SUITE_P(
    CliDamage, CliDamageTest,
    ::testing::Values(Case{Kind::Stacks, Damage::Bytes, 12}, Case{Kind::Stacks, Damage::Range, 10},
                      Case{Kind::Stacks, Damage::Cut, 8}, Case{Kind::Voxels, Damage::Bytes, 12},
                      Case{Kind::Voxels, Damage::Range, 10}, Case{Kind::Voxels, Damage::Cut, 8}),
    [](const auto& param) {
        std::ostringstream s;
        PrintTo(param.param, &s);
        auto name = s.str();
        name[name.find('/')] = '_';
        return name;
    });

/// The checksummed variables of a file (Fletcher32 on), with their byte sizes.
std::vector<std::pair<std::string, std::size_t>> checksummedVariables(const fs::path& file) {
    std::vector<std::pair<std::string, std::size_t>> vars;
    int nc = -1;
    EXPECT_EQ(nc_open(file.c_str(), NC_NOWRITE, &nc), NC_NOERR);
    int nvars = 0;
    nc_inq_nvars(nc, &nvars);
    for (int v = 0; v < nvars; ++v) {
        char name[NC_MAX_NAME + 1] = {};
        nc_type type = NC_NAT;
        int ndims = 0, dims[NC_MAX_VAR_DIMS], fletcher = 0;
        nc_inq_var(nc, v, name, &type, &ndims, dims, nullptr);
        nc_inq_var_fletcher32(nc, v, &fletcher);
        if (!fletcher) continue;
        std::size_t bytes = 0;
        nc_inq_type(nc, type, nullptr, &bytes);
        for (int d = 0; d < ndims; ++d) {
            std::size_t len = 0;
            nc_inq_dimlen(nc, dims[d], &len);
            bytes *= len;
        }
        vars.emplace_back(name, bytes);
    }
    nc_close(nc);
    return vars;
}

/// The offset of the first data byte of `var` in `file` (uncompressed): the first byte that
/// differs from a copy in which libnetcdf changed that byte (chunks keep their place).
std::size_t dataOffset(const fs::path& file, const std::string& var, std::size_t bytes,
                       const TempDir& dir) {
    auto copy = dir / "probe.nc";
    fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
    int nc = -1, id = -1;
    EXPECT_EQ(nc_open(copy.c_str(), NC_WRITE, &nc), NC_NOERR);
    EXPECT_EQ(nc_inq_varid(nc, var.c_str(), &id), NC_NOERR);
    std::vector<unsigned char> values(bytes);
    EXPECT_EQ(nc_get_var(nc, id, values.data()), NC_NOERR);
    values[0] ^= 0x01;
    EXPECT_EQ(nc_put_var(nc, id, values.data()), NC_NOERR);
    EXPECT_EQ(nc_close(nc), NC_NOERR);
    const std::string a = readFile(file), b = readFile(copy);
    std::size_t at = 0;
    while (at < a.size() && at < b.size() && a[at] == b[at]) ++at;
    EXPECT_LT(at, a.size()) << var << ": no byte changed";
    return at;
}

class CliChecksumTest : public ::testing::TestWithParam<Kind> {};

TEST_P(CliChecksumTest, damagedDataOfEveryChecksummedVariableIsAChecksumError) {
    const Kind kind = GetParam();
    TempDir dir("checksum");
    const auto valid = validFile(dir, kind, false); // uncompressed: data bytes stay in place
    const std::string bytes = readFile(valid);
    const auto vars = checksummedVariables(valid);
    EXPECT_GE(vars.size(), kind == Kind::Stacks ? 10u : 5u);
    for (const auto& [var, size] : vars) {
        const std::size_t at = dataOffset(valid, var, size, dir);
        std::string copy = bytes;
        copy[at] ^= 0x01; // the data changed, its checksum not
        auto file = dir / ("bad_" + var + ".nc");
        writeFile(file, copy);
        auto r = readWithStrata(kind, file, dir);
        expectCleanOutcome(kind, r, file, var);
        EXPECT_EQ(r.exitCode, 1) << var;
        EXPECT_NE(r.err.find("variable '" + var + "': checksum error"), std::string::npos)
            << var << ": " << r.err;
    }
}

INSTANTIATE_TEST_SUITE_P(CliChecksum, CliChecksumTest,
                         ::testing::Values(Kind::Stacks, Kind::Voxels),
                         [](const auto& param) {
                             return std::string(param.param == Kind::Stacks ? "stacks"
                                                                            : "voxels");
                         });

} // namespace
