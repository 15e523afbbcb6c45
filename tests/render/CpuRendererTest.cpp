// The CPU reference renderer on small synthetic models: what each visual operation must show.

#include "render/RenderModels.hpp"

#include "strata/render/CpuRenderer.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace strata::render {
namespace {

using test::Layer;

RenderOptions smallFlat(std::uint32_t w = 128, std::uint32_t h = 96) {
    RenderOptions o;
    o.camera.width = w;
    o.camera.height = h;
    o.shading.enabled = false;
    return o;
}

RenderedImage renderOf(const StackGrid& g, const RenderOptions& o, Scene* sceneOut = nullptr) {
    return test::renderOnCpu(g, o, sceneOut);
}

// Distinct colours met going down the centre column of an image, in order.
std::vector<Rgb> bandsDownColumn(const RenderedImage& img, std::uint32_t x) {
    std::vector<Rgb> bands;
    for (std::uint32_t y = 0; y < img.height; ++y) {
        const auto c = test::pixelAt(img, x, y);
        if (c == Rgb{255, 255, 255}) continue;
        if (bands.empty() || !(bands.back() == c)) bands.push_back(c);
    }
    return bands;
}

TEST(CpuRenderer, EveryVisibleMaterialKeepsItsColourWithoutShading) {
    const auto g = test::foldedModel();
    const auto img = renderOf(g, smallFlat());
    for (MaterialId m = 1; m <= 3; ++m)
        EXPECT_GT(test::countColour(img, test::modelColour(m)), 20u) << "material " << m;
}

TEST(CpuRenderer, HiddenMaterialLeavesNoPixelOfItsColour) {
    const auto g = test::foldedModel();
    auto o = smallFlat();
    o.hidden = {3};
    const auto img = renderOf(g, o);
    EXPECT_EQ(test::countColour(img, test::modelColour(3)), 0u);
    EXPECT_GT(test::countColour(img, test::modelColour(2)), 20u); // now seen from above
}

// 20 layers of 1 cm, 9000 m above the datum: every one shows, both when z_base sits at the
// layers and when the layers are 9000 m above z_base (heights in float32 keep 1 mm there;
// the half floats of the thesis keep 8 m).
class ThinLayersAtAltitude : public ::testing::TestWithParam<double> {};

TEST_P(ThinLayersAtAltitude, EveryCentimetreLayerShows) {
    const double zBase = GetParam();
    const double gap = 9000.0 - zBase; // unknown below the layers
    const auto g = test::columnsModel(1, 1, 0.1, 250000.0, 6100000.0, zBase, 2, [&](auto, auto) {
        std::vector<Layer> col;
        if (gap > 0.0) col.push_back({kUnknownMaterial, gap});
        for (int k = 0; k < 20; ++k) col.push_back({MaterialId(1 + k % 2), 0.01});
        return col;
    });
    auto o = smallFlat(64, 128);
    o.camera.target = Point3{250000.05, 6100000.05, 9000.1};
    o.camera.eye = Point3{250000.05, 6100000.05 - 0.45, 9000.1};
    const auto img = renderOf(g, o);
    const auto bands = bandsDownColumn(img, 32);
    ASSERT_EQ(bands.size(), 20u);
    for (std::size_t k = 0; k < bands.size(); ++k)
        EXPECT_EQ(bands[k], test::modelColour(MaterialId(k % 2 == 0 ? 2 : 1))) << k;
}

INSTANTIATE_TEST_SUITE_P(ZBase, ThinLayersAtAltitude, ::testing::Values(9000.0, 0.0));

TEST(CpuRenderer, ZScaleStretchesTheModelVertically) {
    const auto g = test::columnsModel(4, 4, 100.0, 0.0, 0.0, 0.0, 2, [](auto, auto) {
        return std::vector<Layer>{{1, 10.0}, {2, 10.0}};
    });
    const auto rowsCovered = [&](double zScale) {
        auto o = smallFlat(128, 128);
        o.camera = viewPreset(ViewPreset::South);
        o.camera.width = o.camera.height = 128;
        o.camera.distanceM = 600.0;
        o.zScale = zScale;
        const auto img = renderOf(g, o);
        std::uint32_t rows = 0;
        for (std::uint32_t y = 0; y < img.height; ++y) rows += !(test::pixelAt(img, 64, y) == Rgb{255, 255, 255});
        return rows;
    };
    const double r1 = rowsCovered(1.0), r5 = rowsCovered(5.0);
    EXPECT_GT(r1, 3.0);
    EXPECT_NEAR(r5 / r1, 5.0, 0.6);
}

TEST(CpuRenderer, SectionShowsTheMaterialsSamplingFindsOnThePlane) {
    const auto g = test::foldedModel();
    auto o = smallFlat(160, 120);
    o.zScale = 20.0;
    // Cut away the south-west half (the camera's side), through the centre.
    const double cx = 120000.0 + 12 * 50.0, cy = 480000.0 + 9 * 50.0;
    o.sections.push_back({{cx, cy, 0.0}, {-1.0, -1.0, 0.0}});
    Scene scene;
    const auto img = renderOf(g, o, &scene);
    std::size_t onPlane = 0, agree = 0;
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) {
            if (!std::isfinite(img.depth[std::size_t(y) * img.width + x])) continue;
            const auto p = test::hitPoint(scene, img, x, y, 0.0);
            if (std::abs((p.x - cx) + (p.y - cy)) > 1e-3) continue; // not on the cut face
            ++onPlane;
            const auto q = test::hitPoint(scene, img, x, y, 1e-3);
            agree += test::pixelAt(img, x, y) == test::modelColour(g.sample(q));
        }
    EXPECT_GT(onPlane, 500u);
    EXPECT_GE(double(agree), 0.99 * double(onPlane));
}

TEST(CpuRenderer, BoreholeDisplayShowsOnlyFlaggedCells) {
    auto g = test::foldedModel(12, 10);
    std::vector<std::uint8_t> flags(g.cellCount(), 0);
    flags[3 + 12 * 4] = kCellFlagBorehole;
    flags[8 + 12 * 6] = kCellFlagBorehole;
    g.setCellFlags(flags);
    auto o = smallFlat(160, 120);
    o.zScale = 20.0;
    o.boreholes = true;
    Scene scene;
    const auto img = renderOf(g, o, &scene);
    std::set<std::uint64_t> cells;
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) {
            if (!std::isfinite(img.depth[std::size_t(y) * img.width + x])) continue;
            const auto p = test::hitPoint(scene, img, x, y, 1e-4);
            const auto c = g.grid().cellAt(p.x, p.y);
            ASSERT_TRUE(c);
            cells.insert(g.grid().cellNumber(*c));
        }
    EXPECT_EQ(cells, (std::set<std::uint64_t>{3 + 12 * 4, 8 + 12 * 6}));
    // With context, the rest shows through faintly.
    o.contextOpacity = 0.3;
    const auto ctx = renderOf(g, o);
    std::size_t hit = 0;
    for (float d : ctx.depth) hit += std::isfinite(d);
    EXPECT_GT(hit, 4 * cells.size() * 10);
}

TEST(CpuRenderer, ExactModeSeesAHairThinLayerThatSteppingMisses) {
    const auto g = test::columnsModel(8, 8, 10.0, 0.0, 0.0, 0.0, 2, [](auto, auto) {
        return std::vector<Layer>{{2, 30.0}, {1, 0.001}};
    });
    auto o = smallFlat(64, 64);
    o.camera = viewPreset(ViewPreset::Top);
    o.camera.width = o.camera.height = 64;
    const auto exact = renderOf(g, o);
    o.mode = SamplingMode::Stepped;
    const auto stepped = renderOf(g, o);
    const auto red = test::modelColour(1);
    EXPECT_GT(test::countColour(exact, red), 2000u);
    EXPECT_LT(test::countColour(stepped, red), 50u);
}

TEST(CpuRenderer, TranslucentLayerCompositesByBeerLambert) {
    // 2 m of material 1 at opacity 0.5 per metre over opaque material 2, seen from the top.
    const auto g = test::columnsModel(4, 4, 10.0, 0.0, 0.0, 0.0, 2, [](auto, auto) {
        return std::vector<Layer>{{2, 10.0}, {1, 2.0}};
    });
    auto o = smallFlat(32, 32);
    o.camera = viewPreset(ViewPreset::Top);
    o.camera.width = o.camera.height = 32;
    o.camera.fovDeg = 2.0; // near-vertical rays: path length 2 m
    o.camera.distanceM = 5000.0;
    o.opacity[1] = 0.5;
    const auto img = renderOf(g, o);
    const auto a = test::modelColour(1), b = test::modelColour(2);
    const auto p = test::pixelAt(img, 16, 16);
    // 1 - (1 - 0.5)^2 = 0.75 of the light stops in the top layer.
    EXPECT_NEAR(p.r, 0.75 * a.r + 0.25 * b.r, 1.01);
    EXPECT_NEAR(p.g, 0.75 * a.g + 0.25 * b.g, 1.01);
    EXPECT_NEAR(p.b, 0.75 * a.b + 0.25 * b.b, 1.01);
}

TEST(CpuRenderer, OneCellGridAndShadingGiveFiniteImages) {
    const auto g = test::columnsModel(1, 1, 1.0, 0.0, 0.0, 0.0, 1, [](auto, auto) {
        return std::vector<Layer>{{1, 1.0}};
    });
    RenderOptions o;
    o.camera.width = 48;
    o.camera.height = 36;
    const auto img = renderOf(g, o);
    std::size_t hit = 0;
    for (float d : img.depth) hit += std::isfinite(d);
    EXPECT_GT(hit, 100u);
}

TEST(CpuRenderer, SceneRefusesWhatItCannotDraw) {
    const auto g = test::foldedModel(4, 4);
    RenderOptions o;
    o.zScale = 0.0;
    EXPECT_THROW(makeScene(g, o), ValueError);
    o = {};
    o.shading.kernel = 4;
    EXPECT_THROW(makeScene(g, o), ValueError);
    o = {};
    o.boreholes = true; // no flagged cells
    EXPECT_THROW(makeScene(g, o), ValueError);
    o = {};
    o.sections.push_back({{0, 0, 0}, {0, 0, 0}});
    EXPECT_THROW(makeScene(g, o), ValueError);
}

} // namespace
} // namespace strata::render
