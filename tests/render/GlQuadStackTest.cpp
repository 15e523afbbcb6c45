// Ray casting a QuadStack directly on OpenGL (thesis 7.3): the shader walks the quadtree and
// decodes the compressed heightfields; its images against the GL renderer's of the same
// stacks and against the CPU's QuadStack traversal, with the buffers a QuadStack scene pays for.

#include "render/RenderModels.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/quadstack/QuadStackUpload.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/GlRenderer.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace strata::render {
namespace {

class GlQuadStackTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { gl = std::make_unique<GlRenderer>(2); }
    static void TearDownTestSuite() { gl.reset(); }

    // The QuadStack of `g` rendered directly against the stacks, both on OpenGL (the same
    // float arithmetic: whole intervals against cell by cell) and against the CPU's direct
    // traversal (double).
    static void expectSameImage(const StackGrid& g, const RenderOptions& o, const char* what,
                                const quadstack::BuildOptions& build = {}) {
        const auto qs = quadstack::buildQuadStack(g, build);
        const auto bounds = quadstack::computeRayBounds(qs);
        const Scene qsScene = makeScene(qs, bounds, o);
        const auto direct = gl->render(qs, bounds, qsScene);
        const auto defines = gl->stats().defines;
        EXPECT_NE(std::find(defines.begin(), defines.end(), "STRATA_QUADSTACK"), defines.end());
        const auto cpuDirect = shadeCpu(castRaysCpu(qs, bounds, qsScene, 2), qsScene, 2);
        const auto stacks = gl->render(g, makeScene(g, o));
        const auto vsStacks = compareImages(direct, stacks);
        EXPECT_GT(vsStacks.psnrDb, 50.0) << what << ": RMSE " << vsStacks.rmse;
        EXPECT_LT(vsStacks.shareOff2, 0.002) << what;
        const auto vsCpu = compareImages(direct, cpuDirect);
        EXPECT_GT(vsCpu.psnrDb, 40.0) << what << ": against the CPU, RMSE " << vsCpu.rmse;
        EXPECT_GT(test::drawnShare(direct), 0.1) << what << ": the model must cover the image";
    }
    static std::unique_ptr<GlRenderer> gl;
};
std::unique_ptr<GlRenderer> GlQuadStackTest::gl;

TEST_F(GlQuadStackTest, LayeredModelLikeItsStacks) {
    const StackGrid g = test::quadStackTestModel();
    for (const auto& [name, o] : test::quadStackTestScenes(g)) expectSameImage(g, o, name.c_str());
}

TEST_F(GlQuadStackTest, FoldedAndSampleModelsFromEveryView) {
    const StackGrid sample = io::readModel(STRATA_SOURCE_DIR "/samples/geotop_sample.nc");
    for (auto v : {ViewPreset::Oblique, ViewPreset::Top, ViewPreset::North, ViewPreset::Below}) {
        auto o = test::smallImage(30.0);
        o.camera = viewPreset(v);
        o.camera.width = 160;
        o.camera.height = 120;
        const std::string what = "view " + std::to_string(int(v));
        expectSameImage(sample, o, ("the GeoTOP sample, " + what).c_str());
        o.zScale = 10.0; // thin: seen from the side it must still fill a tenth of the image
        expectSameImage(test::foldedModel(), o, ("folded, " + what).c_str());
    }
}

TEST_F(GlQuadStackTest, EveryHeightfieldLayoutDecodesInTheShader) {
    // Heights off any vertical grid (float bits), block sides 1, 3 and 64 (partial blocks,
    // one block per heightfield) and a quantised build: the shader's decoder against the
    // C++ one, through the images.
    const StackGrid folded = test::foldedModel(); // tops are not on a 1 mm grid
    quadstack::BuildOptions b;
    for (std::uint32_t block : {1u, 3u, 64u}) {
        b.blockSize = block;
        expectSameImage(folded, test::smallImage(1.0), ("block " + std::to_string(block)).c_str(), b);
    }
    const StackGrid g = test::quadStackTestModel();
    b.blockSize = 8;
    b.quantumM = 0.25;
    const auto quantised = quadstack::quantizeHeights(g, 0.25);
    expectSameImage(quantised, test::smallImage(20.0), "quantised to 0.25 m", b);
}

TEST_F(GlQuadStackTest, DegenerateTrees) {
    // One cell; one gstack for the whole grid (a tree of depth 1); one cell per leaf.
    const auto one = test::columnsModel(1, 1, 100.0, 1000.0, 2000.0, -20.0, 3, [](auto, auto) {
        return std::vector<test::Layer>{{1, 5.0}, {2, 0.01}, {3, 8.0}};
    });
    expectSameImage(one, test::smallImage(5.0), "one cell");
    const auto flat = test::columnsModel(17, 9, 50.0, 1000.0, 2000.0, -20.0, 3, [](auto, auto) {
        return std::vector<test::Layer>{{1, 4.0}, {2, 2.0}, {3, 6.0}};
    });
    ASSERT_EQ(quadstack::buildQuadStack(flat).nodes().size(), 1u);
    expectSameImage(flat, test::smallImage(20.0), "a single gstack");
    const auto checker = test::columnsModel(13, 11, 50.0, 1000.0, 2000.0, -20.0, 3, [](auto i, auto j) {
        const MaterialId m = MaterialId(1 + (i + 2 * j) % 3);
        return std::vector<test::Layer>{{m, 3.0 + 0.5 * double(i)}, {MaterialId(1 + m % 3), 2.0}};
    });
    expectSameImage(checker, test::smallImage(20.0), "one cell per leaf");
}

TEST_F(GlQuadStackTest, BuffersAreTheQuadStacksOwnAndFlagsOnlyForBoreholes) {
    auto g = test::foldedModel(12, 10);
    std::vector<std::uint8_t> flags(g.cellCount(), 0);
    flags[3 + 12 * 4] = flags[8 + 12 * 6] = kCellFlagBorehole;
    g.setCellFlags(flags);
    const auto qs = quadstack::buildQuadStack(g);
    const auto bounds = quadstack::computeRayBounds(qs);
    auto o = test::smallImage(1.0);
    gl->render(qs, bounds, makeScene(qs, bounds, o));
    const std::vector<std::string> own{"cell_top",          "effective_gstacks",
                                       "gstack_entries",    "heightfield_index",
                                       "heightfields",      "material_shades",
                                       "quadtree"};
    EXPECT_EQ(gl->stats().buffers, own);
    EXPECT_EQ(gl->stats().tiles, 0u);
    // The compressed pool is uploaded as it is, not expanded.
    const auto up = quadstack::makeQuadStackUpload(qs, bounds);
    EXPECT_EQ(up.pool.size(), qs.heightfields().words().size());
    EXPECT_EQ(gl->stats().bufferBytes - 160 * 120 * 24,
              up.bytes() + 4 * bounds.cellTop.size() + 4 * 4 * qs.materials().size())
        << "the buffers are the records, the pool, the cell tops and the material shades";
    o.boreholes = true;
    o.contextOpacity = 0.2;
    expectSameImage(g, o, "borehole display");
    gl->render(qs, bounds, makeScene(qs, bounds, o));
    auto withFlags = own;
    withFlags.insert(withFlags.begin(), "cell_flags");
    EXPECT_EQ(gl->stats().buffers, withFlags);
    EXPECT_EQ(gl->stats().defines, (std::vector<std::string>{"STRATA_BOREHOLES", "STRATA_QUADSTACK",
                                                             "STRATA_SHADING", "STRATA_TRANSLUCENT"}));
}

TEST_F(GlQuadStackTest, AGridAndItsQuadStackInTurnAreEachUploaded) {
    const auto g = test::foldedModel();
    const auto qs = quadstack::buildQuadStack(g);
    const auto bounds = quadstack::computeRayBounds(qs);
    const auto o = test::smallImage(1.0);
    const auto first = gl->render(g, makeScene(g, o));
    const auto direct = gl->render(qs, bounds, makeScene(qs, bounds, o));
    const auto again = gl->render(g, makeScene(g, o));
    EXPECT_EQ(first.rgba, again.rgba);
    EXPECT_GT(compareImages(first, direct).psnrDb, 50.0);
}

TEST_F(GlQuadStackTest, SteppedModeIsRefused) {
    const auto qs = quadstack::buildQuadStack(test::foldedModel());
    auto o = test::smallImage(1.0);
    o.mode = SamplingMode::Stepped;
    EXPECT_THROW(gl->render(qs, quadstack::computeRayBounds(qs), makeScene(qs, o)),
                 UnsupportedError);
}

} // namespace
} // namespace strata::render
