// strata quadstack build, and QuadStack files through convert, info, sample and calc, as a
// user would run them on the bundled sample.

#include "CliTestUtil.hpp"

#include "strata/io/image/ImageRead.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/quadstack/RayBounds.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {
const std::string kSample = "samples/geotop_sample.nc";

std::filesystem::path sample() { return sourceDir() / kSample; }

// The sample's stacks as convert writes them (the reference every QuadStack path must equal).
StackGrid sampleStacks(const TempDir& dir) {
    auto r = strataCli("convert -q " + q(sample()) + " " + q(dir / "stacks.nc"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return io::readStackNetcdf(dir / "stacks.nc");
}
} // namespace

TEST(CliQuadStackTest, buildReportsAndTheFileHoldsTheSameModel) {
    TempDir dir("qs-build");
    auto r = strataCli("quadstack build -q " + q(sample()) + " " + q(dir / "m.qs.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("memory breakdown (thesis table 7.7)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tree + attributes"), std::string::npos);
    EXPECT_NE(r.out.find("bits/voxel:"), std::string::npos);
    const auto qs = io::readQuadStackNetcdf(dir / "m.qs.nc");
    EXPECT_EQ(qs.toStackGrid(), sampleStacks(dir));
    // The report in JSON: smaller than the stacks in memory, on the voxel grid, lossless.
    r = strataCli("quadstack build -q --json --block 4 " + q(sample()) + " " + q(dir / "b4.qs.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_LT(j["total_bytes"].get<double>(), j["sbr_total_bytes"].get<double>());
    EXPECT_EQ(j["max_height_error_m"].get<double>(), 0.0);
    EXPECT_EQ(j["quadstack"]["block_size"].get<int>(), 4);
    EXPECT_EQ(j["quadstack"]["height_step_m"].get<double>(), 0.5);
}

TEST(CliQuadStackTest, infoPrintsTheBreakdownWithTheStackKeys) {
    TempDir dir("qs-info");
    ASSERT_EQ(strataCli("quadstack build -q " + q(sample()) + " " + q(dir / "m.qs.nc")).exitCode, 0);
    auto r = strataCli("info --json " + q(dir / "m.qs.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "quadstack");
    const auto stacks = nlohmann::json::parse(strataCli("info --json " + q(sample())).out);
    for (const char* key : {"stacks", "intervals", "max_stack_size"}) EXPECT_EQ(j[key], stacks[key]) << key;
    EXPECT_EQ(j["materials"].size(), stacks["materials"].size());
    EXPECT_EQ(j["sbr_total_bytes"], stacks["total_bytes"]);
    const auto& qsj = j["quadstack"];
    const double parts = qsj["tree_and_attributes"]["bytes"].get<double>() +
                         qsj["heightfields_bytes"]["bytes"].get<double>() +
                         qsj["mipmaps"]["bytes"].get<double>() + qsj["flag_bytes"].get<double>();
    EXPECT_EQ(parts, qsj["total_with_mipmaps_bytes"].get<double>());
    EXPECT_EQ(parts - qsj["mipmaps"]["bytes"].get<double>(), j["total_bytes"].get<double>());
    EXPECT_GT(qsj["mipmaps"]["bytes"].get<double>(), 0.0);
    // Counted from the tree, as many bytes as the bounds a direct render builds.
    const auto qs = io::readQuadStackNetcdf(dir / "m.qs.nc");
    EXPECT_EQ(qsj["mipmaps"]["bytes"].get<std::uint64_t>(),
              quadstack::computeRayBounds(qs).bytes());
    EXPECT_EQ(j["z_top"].get<double>(), qs.zBase() + double(qs.maxTop()));
    EXPECT_LT(j["bits_per_voxel"].get<double>(), stacks["bits_per_voxel"].get<double>());
    r = strataCli("info " + q(dir / "m.qs.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("(quadstack)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("heightfields"), std::string::npos);
    EXPECT_NE(r.out.find("min-max mipmaps"), std::string::npos);
}

TEST(CliQuadStackTest, convertReadsAndWritesQuadStacks) {
    TempDir dir("qs-convert");
    const StackGrid reference = sampleStacks(dir);
    // By the naming convention, and by --format with any .nc name.
    ASSERT_EQ(strataCli("convert -q " + q(sample()) + " " + q(dir / "a.qs.nc")).exitCode, 0);
    ASSERT_EQ(strataCli("convert -q --format quadstack " + q(sample()) + " " + q(dir / "b.nc")).exitCode, 0);
    EXPECT_TRUE(io::isQuadStackNetcdf(dir / "a.qs.nc"));
    EXPECT_TRUE(io::isQuadStackNetcdf(dir / "b.nc"));
    // Read back by the attribute: to stacks, and to voxels equal to converting the source.
    auto r = strataCli("convert -q " + q(dir / "b.nc") + " " + q(dir / "back.nc") + " --format stacks");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(io::readStackNetcdf(dir / "back.nc"), reference);
}

TEST(CliQuadStackTest, sampleAndCalcLoadQuadStackFiles) {
    TempDir dir("qs-sample");
    ASSERT_EQ(strataCli("quadstack build -q " + q(sample()) + " " + q(dir / "m.qs.nc")).exitCode, 0);
    const auto points = sourceDir() / "samples/points.csv";
    auto fromStacks = strataCli("sample " + q(sample()) + " --points " + q(points));
    auto fromQs = strataCli("sample " + q(dir / "m.qs.nc") + " --points " + q(points));
    ASSERT_EQ(fromQs.exitCode, 0) << fromQs.err;
    EXPECT_EQ(fromQs.out, fromStacks.out);
    EXPECT_FALSE(fromQs.out.empty());
    // calc's load reads it as the model it came from.
    for (const auto& [name, file] : {std::pair{"qs", dir / "m.qs.nc"}, std::pair{"src", sample()}})
        std::ofstream(dir / (std::string(name) + ".sma"))
            << "m = load(\"" << file.string() << "\")\nprint(m)\n";
    auto r = strataCli("calc -q " + q(dir / "qs.sma"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, strataCli("calc -q " + q(dir / "src.sma")).out);
    EXPECT_NE(r.out.find("35517 intervals"), std::string::npos) << r.out;
}

TEST(CliQuadStackTest, renderRayCastsTheQuadStackOnTheCpuAndOnOpenGl) {
    TempDir dir("qs-render");
    ASSERT_EQ(strataCli("quadstack build -q " + q(sample()) + " " + q(dir / "m.qs.nc")).exitCode, 0);
    for (const std::string renderer : {" --cpu", ""}) {
        const std::string opts = " --z-scale 30 --size 320x240 --no-legend" + renderer;
        auto r = strataCli("render " + q(dir / "m.qs.nc") + " " + q(dir / "qs.png") + opts);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.err.find("QuadStack ray cast directly"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("OpenGL") == std::string::npos, !renderer.empty()) << r.err;
        r = strataCli("render " + q(sample()) + " " + q(dir / "stacks.png") + opts);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto a = io::readImageRgba(dir / "qs.png"), b = io::readImageRgba(dir / "stacks.png");
        ASSERT_EQ(a.rgba.size(), b.rgba.size());
        std::size_t off = 0;
        for (std::size_t k = 0; k < a.rgba.size(); ++k)
            off += std::abs(int(a.rgba[k]) - int(b.rgba[k])) > 2;
        EXPECT_LT(off, a.rgba.size() / 500)
            << renderer << ": " << off << " channel values differ by more than 2";
    }
    // Stepped mode renders the stacks.
    auto r = strataCli("render " + q(dir / "m.qs.nc") + " " + q(dir / "st.png") +
                       " --cpu --z-scale 30 --size 320x240 --no-legend --mode stepped");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("ray cast directly"), std::string::npos) << r.err;
}

TEST(CliQuadStackTest, quantumBoundsTheErrorOnRealFloatHeights) {
    TempDir dir("qs-quantum");
    const auto regis = sourceDir() / "../shared/data/real/regis_layer_model_noord_holland/small_model.nc";
    ASSERT_TRUE(std::filesystem::exists(regis))
        << "the real REGIS layer model is missing: " << regis << " (../shared/data/real)";
    auto lossless = strataCli("quadstack build -q --json " + q(regis) + " " + q(dir / "l.qs.nc"));
    ASSERT_EQ(lossless.exitCode, 0) << lossless.err;
    auto r = strataCli("quadstack build -q --json --quantum 0.01 " + q(regis) + " " + q(dir / "q.qs.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto jl = nlohmann::json::parse(lossless.out), jq = nlohmann::json::parse(r.out);
    EXPECT_EQ(jl["max_height_error_m"].get<double>(), 0.0);
    EXPECT_LE(jq["max_height_error_m"].get<double>(), 0.005);
    EXPECT_GT(jq["max_height_error_m"].get<double>(), 0.0);
    EXPECT_LT(jq["total_bytes"].get<double>(), jl["total_bytes"].get<double>());
}

TEST(CliQuadStackTest, errorsAndHelp) {
    TempDir dir("qs-errors");
    auto r = strataCli("quadstack");
    EXPECT_EQ(r.exitCode, 2);
    r = strataCli("quadstack build --help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("--quantum"), std::string::npos) << r.out;
    r = strataCli("quadstack build " + q(sample()) + " " + q(dir / "x.qs.nc") + " --block 0");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    // A damaged QuadStack file: a clear error naming it, exit 1, never a crash.
    ASSERT_EQ(strataCli("quadstack build -q " + q(sample()) + " " + q(dir / "m.qs.nc")).exitCode, 0);
    const auto size = std::filesystem::file_size(dir / "m.qs.nc");
    std::filesystem::copy_file(dir / "m.qs.nc", dir / "cut.qs.nc");
    std::filesystem::resize_file(dir / "cut.qs.nc", size / 2);
    r = strataCli("info " + q(dir / "cut.qs.nc"));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("cut.qs.nc"), std::string::npos) << r.err;
}
