// load reads its file under the caller's read scope (the CLI's crash guard), so that a crash
// inside libhdf5 while a script loads a damaged file names that file instead of ending calc
// with a bare signal. The scope is the caller's: the script library installs no handlers.

#include "strata/script/Checker.hpp"
#include "strata/script/Interpreter.hpp"
#include "strata/script/Parser.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

using namespace strata;
namespace fs = std::filesystem;

namespace {

/// What a recording read scope saw.
struct ScopeLog {
    std::vector<fs::path> paths; ///< the file of every scope, in order
    int depth = 0;               ///< scopes open now
    int readsInside = 0;         ///< reads that ran inside a scope
};

/// Run `text` with a read scope that records into `log`.
std::map<std::string, script::Value> runWithScope(const std::string& text, ScopeLog& log) {
    auto program = script::parseScript(text, "t.sma");
    const auto& reg = script::standardFunctions();
    script::checkProgram(program, reg, {});
    script::RunOptions o;
    o.readScope = [&log](const fs::path& path, const std::function<void()>& read) {
        log.paths.push_back(path);
        ++log.depth;
        read();
        ++log.readsInside;
        --log.depth;
    };
    return script::runProgram(program, reg, {}, o);
}

} // namespace

TEST(ScriptReadScope, loadDetectsAndReadsInsideTheScopeNamingTheFile) {
    const fs::path model = fs::path(STRATA_SOURCE_DIR) / "samples" / "geotop_sample.nc";
    ScopeLog log;
    auto vars = runWithScope("m = load(\"" + model.string() + "\")", log);
    ASSERT_TRUE(vars.count("m"));
    EXPECT_GT(vars.at("m").asStacks().cellCount(), 0u);
    // Format detection (which opens the NetCDF file) and the read itself.
    ASSERT_EQ(log.paths.size(), 2u);
    EXPECT_EQ(log.paths[0], model);
    EXPECT_EQ(log.paths[1], model);
    EXPECT_EQ(log.readsInside, 2);
    EXPECT_EQ(log.depth, 0);
}

TEST(ScriptReadScope, anErrorInsideTheScopeStillReachesTheScript) {
    const fs::path bad = fs::temp_directory_path() / "strata-read-scope-not-netcdf.nc";
    {
        std::FILE* f = std::fopen(bad.string().c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fputs("CDF\x01 not really a NetCDF file", f);
        std::fclose(f);
    }
    ScopeLog log;
    try {
        runWithScope("m = load(\"" + bad.string() + "\")", log);
        ADD_FAILURE() << "a damaged file loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
    fs::remove(bad);
    ASSERT_FALSE(log.paths.empty());
    EXPECT_EQ(log.paths.front(), bad);
}
