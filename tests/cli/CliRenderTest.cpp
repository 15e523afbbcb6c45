// strata render run as a user would: the sample to PNG (OpenGL and CPU), sections, hidden
// materials, boreholes, depth images, the error report, and what it refuses.

#include "CliTestUtil.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

using namespace strata;
using namespace strata::test;

namespace {
const std::string kSample = "samples/geotop_sample.nc --legend samples/geotop_lithoklasse.csv";

CommandResult render(const std::string& args) {
    return runCommand("cd " + q(sourceDir()) + " && " + shellQuote(STRATA_EXE) + " render " + args);
}

// Width, height, bit depth and colour type from a PNG's IHDR chunk.
struct PngHeader {
    std::uint32_t width = 0, height = 0;
    int bitDepth = 0, colourType = -1;
};

PngHeader pngHeader(const std::filesystem::path& file) {
    const std::string b = readFile(file);
    PngHeader h;
    if (b.size() < 26 || b.compare(1, 3, "PNG") != 0) return h;
    const auto be32 = [&](std::size_t at) {
        return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
               std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
    };
    h.width = be32(16);
    h.height = be32(20);
    h.bitDepth = std::uint8_t(b[24]);
    h.colourType = std::uint8_t(b[25]);
    return h;
}
} // namespace

TEST(CliRenderTest, sampleRendersAtTheThesisViewportAsRgba) {
    TempDir dir("render-default");
    auto r = render(kSample + " " + q(dir / "sample.png") + " --z-scale 30");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("OpenGL 4."), std::string::npos) << r.err;
    const auto h = pngHeader(dir / "sample.png");
    EXPECT_EQ(h.width, 1056u);
    EXPECT_EQ(h.height, 884u);
    EXPECT_EQ(h.bitDepth, 8);
    EXPECT_EQ(h.colourType, 6); // RGBA
}

TEST(CliRenderTest, imagesTooSmallForTheLegendLeaveItOut) {
    TempDir dir("render-tiny");
    for (const char* size : {"1x1", "20x20", "90x40"}) {
        auto r = render(kSample + " " + q(dir / "t.png") + " --cpu -q --size " + size);
        EXPECT_EQ(r.exitCode, 0) << size << ": " << r.err;
    }
    EXPECT_EQ(pngHeader(dir / "t.png").width, 90u);
}

TEST(CliRenderTest, cpuRendererSectionHiddenMaterialAndDepthImage) {
    TempDir dir("render-cpu");
    auto r = render(kSample + " " + q(dir / "cut.png") +
                    " --cpu --size 200x150 --z-scale 30 --hide antropogeen --hide 1"
                    " --section 102000,489000,0,-1,-1,0 --depth " + q(dir / "depth.png") + " -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(pngHeader(dir / "cut.png").width, 200u);
    const auto d = pngHeader(dir / "depth.png");
    EXPECT_EQ(d.height, 150u);
    EXPECT_EQ(d.bitDepth, 16);
    EXPECT_EQ(d.colourType, 0); // grey
}

TEST(CliRenderTest, reportComparesModesAgainstTheCpuReference) {
    TempDir dir("render-report");
    auto r = render(kSample + " " + q(dir / "r.png") + " --size 160x120 --z-scale 20 --report "
                    "--report-json " + q(dir / "report.json") + " -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("PSNR dB"), std::string::npos) << r.out;
    std::ifstream in(dir / "report.json");
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["runs"].size(), 6u); // cpu exact, gl exact, gl stepped at 4 rates
    EXPECT_EQ(j["runs"][1]["renderer"], "gl");
    EXPECT_EQ(j["runs"][1]["mode"], "exact");
    EXPECT_GE(j["runs"][1]["psnr_db"].is_null() ? 1e9 : j["runs"][1]["psnr_db"].get<double>(), 40.0);
    // Finer steps come closer to the exact image.
    EXPECT_LE(j["runs"][5]["rmse"].get<double>(), j["runs"][2]["rmse"].get<double>());
}

TEST(CliRenderTest, boreholeDisplayOfABoreholeModel) {
    TempDir dir("render-boreholes");
    ASSERT_EQ(runCommand("cd " + q(sourceDir()) + " && " + shellQuote(STRATA_EXE) +
                         " convert samples/boreholes/collars.csv " + q(dir / "bh.nc") +
                         " --intervals samples/boreholes/intervals.csv --cell 200 -q")
                  .exitCode,
              0);
    auto r = render(q(dir / "bh.nc") + " " + q(dir / "bh.png") +
                    " --size 160x120 --z-scale 20 --boreholes --context-opacity 0.1 -q");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(pngHeader(dir / "bh.png").width, 160u);
}

TEST(CliRenderTest, unknownMaterialListsTheModelsMaterials) {
    TempDir dir("render-unknown");
    auto r = render(kSample + " " + q(dir / "x.png") + " --hide kley --cpu --size 40x30");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--hide"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("kley"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean \"klei\"?; the model's materials: antropogeen (0)"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
    auto far = render(kSample + " " + q(dir / "x.png") + " --hide basalt --cpu --size 40x30");
    EXPECT_EQ(far.exitCode, 1);
    EXPECT_NE(far.err.find("the model has \"antropogeen\""), std::string::npos) << far.err;
}

TEST(CliRenderTest, refusesBadOptionsWithUsageErrors) {
    TempDir dir("render-usage");
    const std::string out = q(dir / "x.png");
    for (const char* bad :
         {" --size 100", " --size 0x10", " --view up", " --section 1,2,3", " --opacity klei=2",
          " --z-scale 0", " --mode smooth", " --background pink"}) {
        auto r = render(kSample + " " + out + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("strata render: error:"), std::string::npos) << r.err;
    }
    auto r = render(kSample + " " + out + " --boreholes --cpu --size 40x30");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("borehole"), std::string::npos) << r.err;
}

TEST(CliRenderTest, drapeVectorsAndCutaway) {
    TempDir dir("render-drape");
    // A 4 x 3 pixel PNG over the sample's extent, and two wells and a point as CSV.
    ASSERT_EQ(render(kSample + " " + q(dir / "flat.png") +
                     " --cpu --size 4x3 --no-legend --no-shading --view top -q")
                  .exitCode,
              0);
    writeFile(dir / "wells.csv", "id,x,y,z\nW1,101000,489000,40\nW1,101000,489000,-40\n"
                                 "W2,103000,490000,40\nW2,103000,490000,-40\n,104000,488000,10\n"
                                 "W3,not,a,number\n");
    writeFile(dir / "line.geojson",
              R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":)"
              R"({"type":"LineString","coordinates":[[98500,486500],[105500,491500]]}}]})");
    auto r = render(kSample + " " + q(dir / "d.png") + " --size 160x120 --z-scale 30 --drape " +
                    q(dir / "flat.png") + " --drape-extent 98000,486000,106000,492000 "
                    "--drape-blend 0.5 --vector " + q(dir / "wells.csv") + " --vector " +
                    q(dir / "line.geojson") + " --cutaway 100,100,5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("wells.csv:7: no position (x, y, z), row skipped"), std::string::npos) << r.err;
    EXPECT_EQ(pngHeader(dir / "d.png").width, 160u);
    // A georeferenced drape in another SRS is refused with the gdalwarp call that fixes it.
    auto bad = render(kSample + " " + q(dir / "e.png") + " --size 40x30 --cpu --drape " +
                      q(sourceDir() / "../shared/data/real/olinda_dem_landsat/L7_ETMs.tif"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("gdalwarp -t_srs"), std::string::npos) << bad.err;
}
