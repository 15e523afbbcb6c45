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

RenderedImage direct(const quadstack::QuadStack& qs, const RenderOptions& o) {
    const Scene scene = makeScene(qs, o);
    return shadeCpu(castRaysCpu(qs, quadstack::computeRayBounds(qs), scene, 2), scene, 2);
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

TEST(QuadStackRender, SteppedModeIsRefused) {
    const auto qs = quadstack::buildQuadStack(test::foldedModel());
    auto o = test::smallImage(1.0);
    o.mode = SamplingMode::Stepped;
    const Scene scene = makeScene(qs, o);
    EXPECT_THROW(castRaysCpu(qs, quadstack::computeRayBounds(qs), scene, 1), UnsupportedError);
}

} // namespace
} // namespace strata::render
