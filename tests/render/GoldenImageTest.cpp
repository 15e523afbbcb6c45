// Small golden images of the CPU reference renderer. After an intended change to how images
// look, regenerate them with
//   STRATA_UPDATE_GOLDEN=1 build/release/tests/render/render_tests --gtest_filter='Golden*'
// and look at the PNGs in tests/render/golden/ before committing them.

#include "render/RenderModels.hpp"

#include "strata/io/image/PreviewPng.hpp"
#include "strata/render/CpuRenderer.hpp"

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace strata::render {
namespace {

// Other compilers and libm versions may move a few edge pixels by one step.
constexpr double kMinPsnrDb = 45.0;

RenderedImage readGolden(const std::filesystem::path& file) {
    OIIO::ImageBuf buf(file.string());
    RenderedImage img;
    if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) return img;
    const auto& spec = buf.spec();
    img.width = std::uint32_t(spec.width);
    img.height = std::uint32_t(spec.height);
    img.rgba.resize(std::size_t(img.width) * img.height * 4);
    buf.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8,
                   img.rgba.data());
    return img;
}

void checkGolden(const char* name, const StackGrid& g, const RenderOptions& o) {
    const auto up = makeStackUpload(g);
    const auto img = renderCpu(g, up, makeScene(g, o), 2);
    const std::filesystem::path file =
        std::filesystem::path(STRATA_SOURCE_DIR) / "tests/render/golden" / name;
    if (std::getenv("STRATA_UPDATE_GOLDEN")) {
        io::writePreviewPng(img.rgba, img.width, img.height, file);
        GTEST_SKIP() << "wrote " << file;
    }
    const auto golden = readGolden(file);
    ASSERT_EQ(golden.width, img.width) << file << " is missing or of another size";
    ASSERT_EQ(golden.height, img.height);
    const auto d = compareImages(img, golden);
    EXPECT_GE(d.psnrDb, kMinPsnrDb) << name << ": rmse " << d.rmse << ", " << d.shareOff2 * 100
                                    << " % of pixels off by more than 2";
}

RenderOptions golden() {
    RenderOptions o;
    o.camera.width = 128;
    o.camera.height = 96;
    o.zScale = 15.0;
    return o;
}

TEST(Golden, FoldedModelOblique) { checkGolden("folded_oblique.png", test::foldedModel(), golden()); }

TEST(Golden, FoldedModelSectionWithHiddenMaterial) {
    auto o = golden();
    o.sections.push_back({{120600.0, 480450.0, 0.0}, {-1.0, -1.0, 0.0}});
    o.hidden = {1};
    checkGolden("folded_section_hidden.png", test::foldedModel(), o);
}

TEST(Golden, FoldedModelTranslucentFromTheEast) {
    auto o = golden();
    const auto size = o.camera;
    o.camera = viewPreset(ViewPreset::East);
    o.camera.width = size.width;
    o.camera.height = size.height;
    o.camera.elevationDeg = 20.0;
    o.opacity[1] = 0.02;
    checkGolden("folded_east_translucent.png", test::foldedModel(), o);
}

} // namespace
} // namespace strata::render
