// A writer killed outright (SIGKILL: no destructor, no clean-up) in the middle of each output
// format leaves the old target intact; the next write to the same target removes the dead
// writer's temporary and leaves none of its own.
#include "CliTestUtil.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace strata::test;
namespace fs = std::filesystem;

namespace {

/// A raw int8 volume (with its sidecar) big enough that writing it takes a while in every
/// format: 240 x 240 cells of wavy, interleaved layers, about a dozen intervals per stack.
fs::path writeBigRawModel(const TempDir& dir) {
    const int nx = 240, ny = 240, nz = 120;
    std::vector<char> v(std::size_t(nx) * ny * nz);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                int shift = (i * 7 + j * 3) % 9 + ((i ^ j) & 3); // boundaries differ per cell
                v[std::size_t(i) + std::size_t(nx) * (j + std::size_t(ny) * k)] =
                    char(1 + ((k + shift) / 10) % 5);
            }
    writeFile(dir / "big.raw", std::string(v.begin(), v.end()));
    writeFile(dir / "big.json",
              R"({"nx": 240, "ny": 240, "nz": 120, "dtype": "int8", "order": "x-fastest",
                  "origin": [0, 0, -60], "spacing": [10, 10, 0.5], "srs": "EPSG:28992",
                  "data": "big.raw"})");
    return dir / "big.json";
}

/// The temporaries of `target` in its folder (`.NAME.tmp...`).
std::vector<fs::path> temporariesOf(const fs::path& target) {
    std::vector<fs::path> found;
    auto prefix = "." + target.filename().string() + ".tmp";
    for (const auto& e : fs::directory_iterator(target.parent_path()))
        if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path());
    return found;
}

/// Start `strata convert IN OUT EXTRA...` as a child process, its output thrown away.
pid_t startConvert(const fs::path& in, const fs::path& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {STRATA_EXE, "convert", in.string(), out.string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_t pid = ::fork();
    if (pid == 0) {
        int null = ::open("/dev/null", O_RDWR);
        ::dup2(null, 0);
        ::dup2(null, 1);
        ::dup2(null, 2);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(STRATA_EXE, argv.data());
        ::_exit(127);
    }
    return pid;
}

/// Kill a writer with SIGKILL as soon as its temporary of `watched` exists; true if it was
/// killed while writing (false if it finished first: the caller tries again).
bool killWhileWriting(const fs::path& in, const fs::path& out, const fs::path& watched,
                      const std::vector<std::string>& extra) {
    pid_t pid = startConvert(in, out, extra);
    int status = 0;
    for (;;) {
        if (!temporariesOf(watched).empty()) {
            ::kill(pid, SIGKILL);
            break;
        }
        if (::waitpid(pid, &status, WNOHANG) == pid) return false; // done before we saw it
        ::usleep(200);
    }
    ::waitpid(pid, &status, 0);
    // Killed before the rename: its temporary is still there, as a killed writer leaves it.
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL && !temporariesOf(watched).empty();
}

struct Case {
    const char* name;                ///< test label
    const char* file;                ///< target file name (its extension picks the format)
    std::vector<std::string> extra;  ///< options of the conversion
    const char* companion = nullptr; ///< a second file written with it (the raw sidecar)
    bool readable = true;            ///< strata reads it back (.vtu is export only)
};

/// Names the case in gtest's output instead of dumping its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class CliKilledWriterTest : public ::testing::TestWithParam<Case> {};

TEST_P(CliKilledWriterTest, oldTargetSurvivesAndNextWriteCleansUp) {
    const Case& c = GetParam();
    TempDir dir("killed");
    auto big = writeBigRawModel(dir);
    auto small = sourceDir() / "samples/geotop_sample.nc";
    auto target = dir / c.file;
    std::vector<fs::path> targets = {target};
    if (c.companion) targets.push_back(dir / c.companion);

    std::string options;
    for (const auto& e : c.extra) options += " " + e;
    auto writeOld = [&] {
        auto r = strataCli("convert " + q(small) + " " + q(target) + " -q" + options);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    };
    writeOld();
    std::vector<std::string> old;
    for (const auto& t : targets) old.push_back(readFile(t));

    bool killed = false;
    for (int attempt = 0; attempt < 5 && !killed; ++attempt) {
        killed = killWhileWriting(big, target, target, c.extra);
        if (!killed) { // it finished: put the old target back and try again
            for (const auto& t : temporariesOf(target)) fs::remove(t);
            writeOld();
            old.clear();
            for (const auto& t : targets) old.push_back(readFile(t));
        }
    }
    ASSERT_TRUE(killed) << "the writer always finished before it could be killed";
    for (std::size_t i = 0; i < targets.size(); ++i)
        EXPECT_EQ(readFile(targets[i]), old[i]) << targets[i] << " changed by a killed writer";
    if (c.readable) { // the old target still reads
        auto info = strataCli("info " + q(c.companion ? dir / c.companion : target));
        EXPECT_EQ(info.exitCode, 0) << info.err;
    }

    // The next write to the same target removes the dead writer's temporaries and its own.
    writeOld();
    for (const auto& t : targets) EXPECT_TRUE(temporariesOf(t).empty()) << t;
}

// Named Cli... first, so tools/test.sh's `ctest -R "^Cli"` runs them.
INSTANTIATE_TEST_SUITE_P(
    CliEveryFormat, CliKilledWriterTest,
    ::testing::Values(Case{"stacks", "out.nc", {}}, Case{"voxels", "out.nc", {"--format", "voxels"}},
                      Case{"gml", "out.gml", {}}, Case{"vtu", "out.vtu", {}, nullptr, false},
                      Case{"raw", "out.raw", {"--format", "raw"}, "out.json"}),
    [](const auto& param) { return std::string(param.param.name); });

} // namespace
