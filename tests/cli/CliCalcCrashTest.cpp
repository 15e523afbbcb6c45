// strata calc's load decodes its file inside the script library, which installs no signal
// handlers: calc gives it the CLI's crash guard as read scope, so a crash inside libhdf5 on a
// damaged file names the file and exits 1, as every other command's read does.
#include "CliTestUtil.hpp"

#include "CrashGuard.hpp"

#include <gtest/gtest.h>

#include <iostream>

using namespace strata::test;
namespace fs = std::filesystem;

namespace {

/// A stack file whose HDF5 global heap collection claims 0xFF00 bytes instead of its 4096:
/// libhdf5 1.10.8 reads past its buffer while libnetcdf opens the variables (the dimension
/// scales live in that heap) and dies of SIGSEGV (tests/fuzz/KNOWN.md).
fs::path forgedHeapFile(const TempDir& dir) {
    auto r = strataCli("convert " + q(sourceDir() / "samples/geotop_sample.nc") + " " +
                       q(dir / "stacks.nc") + " -q");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::string bytes = readFile(dir / "stacks.nc");
    // "GCOL", version 1, 3 reserved bytes, then the collection size (8 bytes, little-endian).
    const auto heap = bytes.find("GCOL\x01");
    EXPECT_NE(heap, std::string::npos) << "no global heap collection";
    if (heap != std::string::npos) bytes[heap + 9] = char(0xff);
    writeFile(dir / "forged-heap.nc", bytes);
    return dir / "forged-heap.nc";
}

} // namespace

TEST(CliCalcCrash, aCrashInsideLibhdf5WhileLoadingNamesTheFile) {
    if (!strata::cli::crashGuardsActive()) GTEST_SKIP() << "sanitizer build: no handlers";
    TempDir dir("calc-crash");
    const fs::path file = forgedHeapFile(dir);
    auto r = strataCli("calc -q --expr " + shellQuote("m = load(\"" + file.string() + "\")"));
    // Without the guard: killed by SIGSEGV (exit 139), no message.
    ASSERT_EQ(r.exitCode, 1) << r.err;
    const std::string crash = "strata calc: error: " + file.string() +
                              ": reading failed inside libhdf5";
    if (r.err.rfind(crash, 0) == 0) {
        EXPECT_NE(r.err.find("(the file is probably damaged)\n"), std::string::npos) << r.err;
    } else {
        // A libhdf5 that refuses the forged heap cleanly: an ordinary error, still naming it.
        std::cerr << "note: libhdf5 no longer crashes on the forged heap: " << r.err;
        EXPECT_EQ(r.err.rfind("strata calc: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    }
}

TEST(CliCalcCrash, aDamagedFileInLoadIsAnErrorNamingIt) {
    TempDir dir("calc-damaged");
    std::string bytes = readFile(sourceDir() / "samples/geotop_sample.nc");
    writeFile(dir / "cut.nc", bytes.substr(0, bytes.size() / 3));
    auto r = strataCli("calc -q --expr " + shellQuote("m = load(\"" + (dir / "cut.nc").string() +
                                                      "\")"));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(r.err.rfind("strata calc: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find((dir / "cut.nc").string()), std::string::npos) << r.err;
}
