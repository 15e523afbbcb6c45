// Draped images (synthetic and the real Olinda Landsat scene over its DEM) and the
// camera-enclosing cut-away box, on the CPU reference and against it on OpenGL.

#include "render/RenderModels.hpp"

#include "strata/core/GridSampling.hpp"
#include "strata/io/image/PreviewPng.hpp"
#include "strata/io/raster/Raster.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/DrapeFile.hpp"
#include "strata/render/GlRenderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace strata::render {
namespace {

const std::filesystem::path kOlinda =
    std::filesystem::path(STRATA_SOURCE_DIR) / "../shared/data/real/olinda_dem_landsat";

// A 16 x 12 pixel image over the folded model's 24 x 18 cells of 50 m; one pixel without data.
DrapeImage checkerImage() {
    DrapeImage d;
    d.grid = Grid2D{120000.0, 480000.0, 75.0, 75.0, 16, 12, ""};
    d.rgba.resize(4 * d.grid.cellCount());
    for (std::uint32_t j = 0; j < 12; ++j)
        for (std::uint32_t i = 0; i < 16; ++i) {
            auto* p = &d.rgba[4 * (i + 16 * j)];
            p[0] = std::uint8_t(16 * i);
            p[1] = std::uint8_t(20 * j);
            p[2] = std::uint8_t((i + j) % 2 ? 230 : 20);
            p[3] = 255;
        }
    d.rgba[4 * (5 + 16 * 6) + 3] = 0;
    return d;
}

RenderOptions topFlat(std::uint32_t w, std::uint32_t h) {
    RenderOptions o;
    o.camera = viewPreset(ViewPreset::Top);
    o.camera.width = w;
    o.camera.height = h;
    o.shading.enabled = false;
    return o;
}

struct Rendered {
    Scene scene;
    RenderedImage image;
};

Rendered cpu(const StackGrid& g, const RenderOptions& o) {
    Rendered r;
    r.image = test::renderOnCpu(g, o, &r.scene);
    return r;
}

GlRenderer& gl() {
    static GlRenderer r(2);
    return r;
}

double glPsnr(const StackGrid& g, const Rendered& c) {
    return compareImages(gl().render(g, c.scene), c.image).psnrDb;
}

TEST(Drape, TopColoursAreTheImageSampledWhereTheRaysHit) {
    const auto g = test::foldedModel();
    auto o = topFlat(120, 90);
    o.drape = checkerImage();
    const auto r = cpu(g, o);
    const auto& d = *o.drape;
    std::vector<double> ch[3];
    for (int c = 0; c < 3; ++c)
        for (std::size_t p = 0; p < d.grid.cellCount(); ++p)
            ch[c].push_back(d.rgba[4 * p + 3] ? d.rgba[4 * p + c] : std::nan(""));
    std::size_t checked = 0, plain = 0;
    for (std::uint32_t y = 0; y < 90; y += 3)
        for (std::uint32_t x = 0; x < 120; x += 3) {
            if (!std::isfinite(r.image.depth[y * 120 + x])) continue;
            const auto p = test::hitPoint(r.scene, r.image, x, y, 0.0);
            const auto px = test::pixelAt(r.image, x, y);
            // Only rays that hit a stack's top (not the side of a higher neighbour).
            const auto cell = g.grid().cellAt(p.x, p.y);
            if (!cell || std::abs(p.z - g.zBase() - g.stack(*cell).top.back()) > 1e-3) continue;
            const double red = sampleBilinear(d.grid, ch[0], p.x, p.y);
            if (std::isnan(red)) { // the pixel without data: the material shows
                plain += px == test::modelColour(3);
                continue;
            }
            EXPECT_NEAR(px.r, red, 1.01) << x << "," << y;
            EXPECT_NEAR(px.g, sampleBilinear(d.grid, ch[1], p.x, p.y), 1.01);
            EXPECT_NEAR(px.b, sampleBilinear(d.grid, ch[2], p.x, p.y), 1.01);
            ++checked;
        }
    EXPECT_GT(checked, 300u);
    EXPECT_GT(plain, 0u);
}

TEST(Drape, BlendMixesImageAndMaterialAndGlAgrees) {
    const auto g = test::foldedModel();
    auto o = topFlat(120, 90);
    o.drape = checkerImage();
    o.drapeBlend = 0.0;
    const auto none = cpu(g, o);
    EXPECT_GT(test::countColour(none.image, test::modelColour(3)), 5000u); // blend 0: material only
    o.drapeBlend = 0.5;
    o.shading.enabled = true;
    o.camera = viewPreset(ViewPreset::Oblique);
    o.camera.width = 160;
    o.camera.height = 120;
    o.zScale = 20.0;
    const auto half = cpu(g, o);
    EXPECT_GE(glPsnr(g, half), 40.0);
    EXPECT_EQ(gl().stats().defines, (std::vector<std::string>{"STRATA_DRAPE", "STRATA_SHADING"}));
    EXPECT_NE(std::find(gl().stats().buffers.begin(), gl().stats().buffers.end(), "drape_texture"),
              gl().stats().buffers.end());
}

TEST(Drape, SteppedModeDrapesTheFirstSampleBelowTheTop) {
    const auto g = test::foldedModel();
    auto o = topFlat(120, 90);
    o.drape = checkerImage();
    o.mode = SamplingMode::Stepped;
    const auto r = cpu(g, o);
    EXPECT_LT(test::countColour(r.image, test::modelColour(3)), 200u); // the image, not material 3
    EXPECT_GE(glPsnr(g, r), 35.0);
}

// The Landsat-7 scene of Olinda (bands 3, 2, 1) on a model whose top is the DEM beside it.
TEST(Drape, RealLandsatSceneOnItsDem) {
    ASSERT_TRUE(std::filesystem::exists(kOlinda))
        << "the real data folder " << kOlinda << " (../shared/data/real) is missing";
    const auto dem = io::readRaster(kOlinda / "olinda_dem_utm25s.tif");
    const auto& dg = dem.grid;
    const auto g = test::columnsModel(dg.nx, dg.ny, dg.dx, dg.x0, dg.y0, -60.0, 2,
                                      [&](std::uint32_t i, std::uint32_t j) {
                                          const double top = dem.at(i, j) + 60.0;
                                          return std::vector<test::Layer>{{1, top - 8.0}, {2, 8.0}};
                                      });
    DrapeReadOptions ro;
    ro.bands = {3, 2, 1};
    auto file = readDrapeFile(kOlinda / "L7_ETMs.tif", ro);
    EXPECT_EQ(file.srs, "EPSG:31985");
    EXPECT_EQ(file.image.grid.nx, 349u);
    RenderOptions o;
    o.camera.width = 176;
    o.camera.height = 147;
    o.zScale = 10.0;
    o.drape = std::move(file.image);
    const auto r = cpu(g, o);
    EXPECT_GE(glPsnr(g, r), 40.0);
    // The scene's own colours, not the two materials', cover the top.
    EXPECT_LT(test::countColour(r.image, test::modelColour(2)), 50u);
    // Kept for a look: build/<preset>/tests/render/tmp/olinda_drape.png.
    if (const char* dir = std::getenv("STRATA_TEST_TMP")) {
        std::filesystem::create_directories(dir);
        io::writePreviewPng(r.image.rgba, r.image.width, r.image.height,
                            std::filesystem::path(dir) / "olinda_drape.png");
    }
}

TEST(Cutaway, BoxAroundTheEyeOpensTheModel) {
    const auto g = test::columnsModel(10, 10, 100.0, 0.0, 0.0, 0.0, 2, [](auto i, auto) {
        return std::vector<test::Layer>{{MaterialId(1 + i % 2), 50.0}};
    });
    RenderOptions o;
    o.camera.width = 64;
    o.camera.height = 48;
    o.shading.enabled = false;
    o.camera.eye = Point3{500.0, 100.0, 25.0}; // inside the block
    o.camera.target = Point3{500.0, 900.0, 25.0};
    const auto inside = cpu(g, o);
    EXPECT_EQ(inside.image.depth[24 * 64 + 32], 0.0f); // the eye sits in rock
    o.cutawayBox = Point3{300.0, 300.0, 30.0};
    const auto open = cpu(g, o);
    EXPECT_NEAR(open.image.depth[24 * 64 + 32], 150.0, 1.0); // the box's far face, 150 m ahead
    EXPECT_GE(glPsnr(g, open), 40.0);
    EXPECT_EQ(gl().stats().defines, (std::vector<std::string>{"STRATA_CUTAWAY"}));
}

} // namespace
} // namespace strata::render
