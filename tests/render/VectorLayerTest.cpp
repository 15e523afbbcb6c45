// Vector layers composited by depth with the volume: hidden by opaque rock, attenuated by
// translucent rock, the same pixels on OpenGL as on the CPU.

#include "render/RenderModels.hpp"

#include "strata/render/CpuRenderer.hpp"
#include "strata/render/GlRenderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strata::render {
namespace {

// A 1 km block of 40 m; a vertical well from 80 m above its top down through it at the centre.
StackGrid block() {
    return test::columnsModel(10, 10, 100.0, 0.0, 0.0, 0.0, 1, [](auto, auto) {
        return std::vector<test::Layer>{{1, 40.0}};
    });
}

RenderOptions sideView() {
    RenderOptions o;
    o.camera = viewPreset(ViewPreset::South);
    o.camera.elevationDeg = 0.0;
    o.camera.width = 120;
    o.camera.height = 90;
    o.camera.target = Point3{500.0, 500.0, 20.0};
    o.camera.distanceM = 1500.0;
    o.shading.enabled = false;
    VectorLayer well;
    well.lines.push_back({{500.0, 0.0, 120.0}, {500.0, 0.0, -20.0}}); // on the south face
    well.colour = {0, 0, 0};
    well.lineWidthPx = 3.0;
    o.vectors.push_back(well);
    return o;
}

RenderedImage cpu(const StackGrid& g, const RenderOptions& o, Scene* out = nullptr) {
    return test::renderOnCpu(g, o, out);
}

// Pixels along the image's centre column, top to bottom, that are black (the well).
int blackRows(const RenderedImage& img) {
    int n = 0;
    for (std::uint32_t y = 0; y < img.height; ++y) n += test::pixelAt(img, 60, y) == Rgb{0, 0, 0};
    return n;
}

TEST(VectorLayers, OpaqueRockHidesTheWellBelowItsTop) {
    const auto g = block();
    auto o = sideView();
    o.vectors[0].lines[0] = {{500.0, 500.0, 120.0}, {500.0, 500.0, -20.0}}; // inside the block
    const auto img = cpu(g, o);
    const int visible = blackRows(img);
    EXPECT_GT(visible, 5); // the part above the model
    // Drawn on the face in front, it is seen down to the model's base.
    const auto front = cpu(g, sideView());
    EXPECT_GT(blackRows(front), visible + 5);
}

TEST(VectorLayers, TranslucentRockAttenuatesTheWell) {
    const auto g = block();
    auto o = sideView();
    o.vectors[0].lines[0] = {{500.0, 500.0, 120.0}, {500.0, 500.0, -20.0}};
    o.opacity[1] = 0.002; // 500 m of rock in front of the well: exp(-1) of its light left
    Scene scene;
    const auto img = cpu(g, o, &scene);
    // A pixel where the well is inside the block: darker than the rock around it.
    std::uint32_t y = 0;
    for (; y < img.height; ++y)
        if (std::isfinite(img.depth[y * 120 + 30]) && test::hitPoint(scene, img, 30, y, 0.0).z < 20.0) break;
    ASSERT_LT(y, img.height);
    const auto well = test::pixelAt(img, 60, y), rock = test::pixelAt(img, 30, y);
    EXPECT_LT(int(well.r) + well.g + well.b, int(rock.r) + rock.g + rock.b - 60);
}

TEST(VectorLayers, GlDrawsTheSamePixelsAndCompilesTheVariant) {
    const auto g = block();
    auto o = sideView();
    o.opacity[1] = 0.01;
    o.shading.enabled = true;
    VectorLayer pts;
    pts.points = {{200.0, 0.0, 60.0}, {800.0, 300.0, 20.0}};
    pts.colour = {255, 0, 255};
    o.vectors.push_back(pts);
    const auto up = makeStackUpload(g);
    const auto scene = makeScene(g, o);
    const auto c = renderCpu(g, up, scene, 2);
    GlRenderer gl(2);
    const auto img = gl.render(g, scene);
    EXPECT_GE(compareImages(img, c).psnrDb, 40.0);
    EXPECT_EQ(gl.stats().defines,
              (std::vector<std::string>{"STRATA_SHADING", "STRATA_TRANSLUCENT", "STRATA_VECTORS"}));
    std::size_t magenta = 0; // the points in front, shaded
    for (std::size_t p = 0; p < c.rgba.size(); p += 4)
        magenta += c.rgba[p] > 120 && c.rgba[p + 1] < 40 && c.rgba[p + 2] > 120;
    EXPECT_GT(magenta, 10u);
}

} // namespace
} // namespace strata::render
