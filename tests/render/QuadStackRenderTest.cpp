// Ray casting a QuadStack directly (thesis 7.3) against rendering its stacks with the CPU
// reference: the same image, for opaque and translucent materials, sections and views.

#include "render/RenderModels.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

namespace strata::render {
namespace {

// As `strata render --cpu` does: the bounds first, the scene's top from them.
RenderedImage direct(const quadstack::QuadStack& qs, const RenderOptions& o) {
    const auto bounds = quadstack::computeRayBounds(qs);
    const Scene scene = makeScene(qs, bounds, o);
    return shadeCpu(castRaysCpu(qs, bounds, scene, 2), scene, 2);
}

RenderedImage viaStacks(const StackGrid& g, const RenderOptions& o) {
    const auto upload = makeStackUpload(g);
    return renderCpu(g, upload, makeScene(g, o), 2);
}

void expectSameImage(const StackGrid& g, const RenderOptions& o, const char* what) {
    const auto qs = quadstack::buildQuadStack(g);
    const auto a = direct(qs, o), b = viaStacks(g, o);
    const auto diff = compareImages(a, b);
    // Whole intervals are composited at once, the stacks cell by cell: the same segments up
    // to rounding of where they meet.
    EXPECT_GT(diff.psnrDb, 55.0) << what << ": RMSE " << diff.rmse;
    EXPECT_LT(diff.shareOff2, 0.002) << what;
    EXPECT_GT(test::drawnShare(a), 0.1) << what << ": the model must cover the image";
}

TEST(QuadStackRender, LayeredModelLikeItsStacks) {
    const StackGrid g = test::quadStackTestModel();
    for (const auto& [name, o] : test::quadStackTestScenes(g)) expectSameImage(g, o, name.c_str());
}

TEST(QuadStackRender, FoldedAndSampleModels) {
    expectSameImage(test::foldedModel(), test::smallImage(1.0), "folded");
    const StackGrid sample = io::readModel(STRATA_SOURCE_DIR "/samples/geotop_sample.nc");
    expectSameImage(sample, test::smallImage(30.0), "the GeoTOP sample");
}

TEST(QuadStackRender, TheSceneFromTheBoundsIsTheSceneFromTheHeightfields) {
    const auto qs = quadstack::buildQuadStack(test::foldedModel());
    const auto o = test::smallImage(3.0);
    const Scene fromPool = makeScene(qs, o);
    const Scene fromBounds = makeScene(qs, quadstack::computeRayBounds(qs), o);
    EXPECT_EQ(fromBounds.boxLo, fromPool.boxLo);
    EXPECT_EQ(fromBounds.boxHi, fromPool.boxHi);
    EXPECT_EQ(fromBounds.camera.eye, fromPool.camera.eye);
}

TEST(QuadStackRender, SteppedModeIsRefused) {
    const auto qs = quadstack::buildQuadStack(test::foldedModel());
    auto o = test::smallImage(1.0);
    o.mode = SamplingMode::Stepped;
    const Scene scene = makeScene(qs, o);
    EXPECT_THROW(castRaysCpu(qs, quadstack::computeRayBounds(qs), scene, 1), UnsupportedError);
}

} // namespace
} // namespace strata::render
