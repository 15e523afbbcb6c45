// Ray casting a QuadStack directly (thesis 7.3) against rendering its stacks with the CPU
// reference: the same image, for opaque and translucent materials, sections and views.

#include "render/RenderModels.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/ModelFormats.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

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
    return renderCpu(g, upload, makeScene(g, upload, o), 2);
}

void expectSameImage(const StackGrid& g, const RenderOptions& o, const char* what) {
    const auto qs = quadstack::buildQuadStack(g);
    const auto a = direct(qs, o), b = viaStacks(g, o);
    const auto diff = compareImages(a, b);
    // Whole intervals are composited at once, the stacks cell by cell: the same segments up
    // to rounding of where they meet.
    EXPECT_GT(diff.psnrDb, 55.0) << what << ": RMSE " << diff.rmse;
    EXPECT_LT(diff.shareOff2, 0.002) << what;
    std::size_t drawn = 0;
    for (std::size_t p = 0; p < a.rgba.size(); p += 4)
        drawn += a.rgba[p] != 255 || a.rgba[p + 1] != 255 || a.rgba[p + 2] != 255;
    EXPECT_GT(drawn, a.rgba.size() / 4 / 10) << what << ": the model must cover the image";
}

RenderOptions options(double zScale) {
    RenderOptions o;
    o.camera.width = 160;
    o.camera.height = 120;
    o.zScale = zScale;
    return o;
}

TEST(QuadStackRender, LayeredModelLikeItsStacks) {
    test::LayeredSpec spec;
    spec.nx = 40, spec.ny = 30, spec.nz = 60, spec.layers = 7, spec.lenses = 4;
    const StackGrid g = buildStacks(test::makeLayeredVolume(spec));
    auto o = options(20.0);
    expectSameImage(g, o, "oblique, opaque");
    o.camera.azimuthDeg = 200;
    o.camera.elevationDeg = 15;
    expectSameImage(g, o, "low, from the south-west");
    o.opacity = {{2, 0.05}, {3, 0.2}};
    expectSameImage(g, o, "translucent layers");
    o.opacity.clear();
    o.sections.push_back({{g.grid().x0 + 1800, g.grid().y0 + 1500, 0}, {1, 0.3, 0}});
    expectSameImage(g, o, "a section");
}

TEST(QuadStackRender, FoldedAndSampleModels) {
    expectSameImage(test::foldedModel(), options(1.0), "folded");
    const StackGrid sample = io::readModel(STRATA_SOURCE_DIR "/samples/geotop_sample.nc");
    expectSameImage(sample, options(30.0), "the GeoTOP sample");
}

TEST(QuadStackRender, TheSceneFromTheBoundsIsTheSceneFromTheHeightfields) {
    const auto qs = quadstack::buildQuadStack(test::foldedModel());
    const auto o = options(3.0);
    const Scene fromPool = makeScene(qs, o);
    const Scene fromBounds = makeScene(qs, quadstack::computeRayBounds(qs), o);
    EXPECT_EQ(fromBounds.boxLo, fromPool.boxLo);
    EXPECT_EQ(fromBounds.boxHi, fromPool.boxHi);
    EXPECT_EQ(fromBounds.camera.eye, fromPool.camera.eye);
}

TEST(QuadStackRender, SteppedModeIsRefused) {
    const auto qs = quadstack::buildQuadStack(test::foldedModel());
    auto o = options(1.0);
    o.mode = SamplingMode::Stepped;
    const Scene scene = makeScene(qs, o);
    EXPECT_THROW(castRaysCpu(qs, quadstack::computeRayBounds(qs), scene, 1), UnsupportedError);
}

} // namespace
} // namespace strata::render
