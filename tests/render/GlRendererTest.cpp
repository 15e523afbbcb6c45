// The OSMesa renderer against the CPU reference, for every visual operation; the shader
// variants and buffers a scene pays for; tiling.

#include "render/RenderModels.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/GlRenderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace strata::render {
namespace {

// GL (float) and CPU (double) images agree this well: measured 47-90 dB on these scenes;
// the differences are pixels where a ray grazes a cell or interval boundary.
constexpr double kMinPsnrDb = 40.0;

class GlRendererTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { gl = std::make_unique<GlRenderer>(2); }
    static void TearDownTestSuite() { gl.reset(); }

    static ImageDifference glAgainstCpu(const StackGrid& g, const RenderOptions& o) {
        const auto up = makeStackUpload(g);
        const auto scene = makeScene(g, o);
        const auto cpu = renderCpu(g, up, scene, 2);
        const auto img = gl->render(g, scene);
        return compareImages(img, cpu);
    }
    static std::unique_ptr<GlRenderer> gl;
};
std::unique_ptr<GlRenderer> GlRendererTest::gl;

RenderOptions small() {
    RenderOptions o;
    o.camera.width = 160;
    o.camera.height = 120;
    o.zScale = 20.0;
    return o;
}

const StackGrid& sampleModel() {
    static const StackGrid g = [] {
        const std::filesystem::path sample = STRATA_SOURCE_DIR "/samples/geotop_sample.nc";
        return io::readModel(sample);
    }();
    return g;
}

TEST_F(GlRendererTest, ContextIsCoreProfileOfAtLeast43) {
    const auto v = gl->version();
    ASSERT_GE(v.size(), 3u);
    EXPECT_TRUE(v[0] > '4' || (v[0] == '4' && v[2] >= '3')) << v;
    EXPECT_NE(v.find("Core"), std::string::npos) << v;
    EXPECT_GE(gl->maxStorageBlockBytes(), 1u << 24);
}

TEST_F(GlRendererTest, MatchesCpuShadedOblique) {
    const auto d = glAgainstCpu(test::foldedModel(), small());
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << "rmse " << d.rmse << " off " << d.shareOff2;
}

TEST_F(GlRendererTest, MatchesCpuOnTheSampleFromEveryView) {
    for (auto v : {ViewPreset::Oblique, ViewPreset::Top, ViewPreset::North, ViewPreset::East,
                   ViewPreset::Below}) {
        auto o = small();
        const auto size = o.camera;
        o.camera = viewPreset(v);
        o.camera.width = size.width;
        o.camera.height = size.height;
        const auto d = glAgainstCpu(sampleModel(), o);
        EXPECT_GE(d.psnrDb, kMinPsnrDb) << "view " << int(v) << " rmse " << d.rmse;
    }
}

TEST_F(GlRendererTest, MatchesCpuWithHiddenAndTranslucentMaterials) {
    auto o = small();
    o.hidden = {1};
    o.opacity[2] = 0.05;
    const auto d = glAgainstCpu(test::foldedModel(), o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << "rmse " << d.rmse;
    EXPECT_EQ(gl->stats().defines,
              (std::vector<std::string>{"STRATA_SHADING", "STRATA_TRANSLUCENT"}));
}

TEST_F(GlRendererTest, MatchesCpuWithSections) {
    auto o = small();
    o.sections.push_back({{120600.0, 480450.0, 0.0}, {-1.0, -1.0, 0.0}});
    o.sections.push_back({{120000.0, 480000.0, -30.0}, {0.0, 0.0, -1.0}}); // cut the bottom off
    const auto d = glAgainstCpu(test::foldedModel(), o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << "rmse " << d.rmse;
    EXPECT_EQ(gl->stats().defines, (std::vector<std::string>{"STRATA_SECTIONS", "STRATA_SHADING"}));
}

TEST_F(GlRendererTest, MatchesCpuInBoreholeDisplayAndUploadsFlagsOnlyThen) {
    auto g = test::foldedModel(12, 10);
    std::vector<std::uint8_t> flags(g.cellCount(), 0);
    flags[3 + 12 * 4] = flags[8 + 12 * 6] = kCellFlagBorehole;
    g.setCellFlags(flags);
    auto o = small();
    glAgainstCpu(g, o);
    EXPECT_EQ(gl->stats().buffers,
              (std::vector<std::string>{"cell_top", "material_shades", "tiles"}));
    o.boreholes = true;
    o.contextOpacity = 0.2;
    const auto d = glAgainstCpu(g, o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << "rmse " << d.rmse;
    EXPECT_EQ(gl->stats().buffers,
              (std::vector<std::string>{"cell_flags", "cell_top", "material_shades", "tiles"}));
    EXPECT_EQ(gl->stats().defines, (std::vector<std::string>{"STRATA_BOREHOLES", "STRATA_SHADING",
                                                             "STRATA_TRANSLUCENT"}));
}

TEST_F(GlRendererTest, PlainSceneCompilesNoOptionalFeature) {
    auto o = small();
    o.shading.enabled = false;
    const auto d = glAgainstCpu(test::foldedModel(), o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb);
    EXPECT_TRUE(gl->stats().defines.empty());
}

TEST_F(GlRendererTest, MatchesCpuInSteppedMode) {
    auto o = small();
    o.mode = SamplingMode::Stepped;
    o.stepRate = 2.0;
    const auto d = glAgainstCpu(test::foldedModel(), o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb - 5.0) << "rmse " << d.rmse; // samples land on boundaries
    EXPECT_EQ(gl->stats().defines, (std::vector<std::string>{"STRATA_SHADING", "STRATA_STEPPED"}));
}

TEST_F(GlRendererTest, CentimetreLayersAt9000mShowInFloat) {
    const auto g = test::columnsModel(1, 1, 0.1, 250000.0, 6100000.0, 0.0, 2, [](auto, auto) {
        std::vector<test::Layer> col{{kUnknownMaterial, 9000.0}};
        for (int k = 0; k < 20; ++k) col.push_back({MaterialId(1 + k % 2), 0.01});
        return col;
    });
    RenderOptions o;
    o.camera.width = 64;
    o.camera.height = 128;
    o.shading.enabled = false;
    o.camera.target = Point3{250000.05, 6100000.05, 9000.1};
    o.camera.eye = Point3{250000.05, 6100000.05 - 0.45, 9000.1};
    const auto img = gl->render(g, makeScene(g, o));
    std::vector<Rgb> bands;
    for (std::uint32_t y = 0; y < img.height; ++y) {
        const auto c = test::pixelAt(img, 32, y);
        if (!(c == Rgb{255, 255, 255}) && (bands.empty() || !(bands.back() == c))) bands.push_back(c);
    }
    EXPECT_EQ(bands.size(), 20u);
}

TEST_F(GlRendererTest, TiledUploadRendersTheSameImage) {
    const auto g = test::foldedModel();
    const auto scene = makeScene(g, small());
    const auto whole = gl->render(g, scene);
    EXPECT_EQ(gl->stats().tiles, 1u);
    gl->limitTileIntervals(g.intervalCount() / 4);
    const auto tiled = gl->render(g, scene);
    EXPECT_GE(gl->stats().tiles, 4u);
    gl->limitTileIntervals(0);
    EXPECT_EQ(tiled.rgba, whole.rgba);
}

} // namespace
} // namespace strata::render

namespace strata::render {
namespace {

// 3000 alternating 1 cm intervals in every stack of a 3 x 3 grid, all translucent: the
// binary search, the exact crossing of every boundary and the compositing of thousands of
// segments agree on both renderers, and the column composites as Beer-Lambert says.
TEST_F(GlRendererTest, ThousandsOfIntervalsInAStack) {
    const auto g = test::columnsModel(3, 3, 1.0, 0.0, 0.0, 0.0, 2, [](auto, auto) {
        std::vector<test::Layer> col;
        for (int k = 0; k < 3000; ++k) col.push_back({MaterialId(1 + k % 2), 0.01});
        return col;
    });
    EXPECT_EQ(g.maxStackSize(), 3000u);
    RenderOptions o;
    o.camera = viewPreset(ViewPreset::Top);
    o.camera.width = 48;
    o.camera.height = 48;
    o.camera.fovDeg = 5.0;
    o.shading.enabled = false;
    o.opacity[1] = o.opacity[2] = 0.5; // 30 m in all: nothing of the background is left
    const auto d = glAgainstCpu(g, o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << "rmse " << d.rmse;
    const auto up = makeStackUpload(g);
    const auto img = renderCpu(g, up, makeScene(g, o), 2);
    const auto c = test::pixelAt(img, 24, 24);
    const auto a = test::modelColour(1), b = test::modelColour(2);
    // Alternating thin layers of equal opacity: each material contributes about half.
    EXPECT_NEAR(c.r, 0.5 * (a.r + b.r), 6.0);
    EXPECT_NEAR(c.g, 0.5 * (a.g + b.g), 6.0);
}

} // namespace
} // namespace strata::render

namespace strata::render {
namespace {

TEST_F(GlRendererTest, SmoothNormalsAgreeAndDifferFromTheCross) {
    auto o = small();
    o.shading.smooth = true;
    const auto d = glAgainstCpu(test::foldedModel(), o);
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << "rmse " << d.rmse;
    EXPECT_EQ(gl->stats().defines,
              (std::vector<std::string>{"STRATA_SHADING", "STRATA_SMOOTH_NORMALS"}));
    const auto g = test::foldedModel();
    const auto smooth = test::renderOnCpu(g, o);
    o.shading.smooth = false;
    const auto cross = test::renderOnCpu(g, o);
    EXPECT_GT(compareImages(smooth, cross).shareOff2, 0.001); // they are different normals
}

} // namespace
} // namespace strata::render
