// Material PNGs: decoded with OpenImageIO and compared pixel by pixel with the raster.

#include "strata/io/image/MaterialPng.hpp"

#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <OpenImageIO/imagebuf.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>

namespace strata::io {
namespace {

/// Options by hand: designated initialisers of a struct with a std::string member trip
/// GCC 12's -Wmissing-field-initializers.
MaterialPngOptions opts(std::uint32_t scale, double exaggeration = 1.0, bool legend = true) {
    MaterialPngOptions o;
    o.pixelScale = scale;
    o.verticalExaggeration = exaggeration;
    o.legend = legend;
    return o;
}

field::MaterialRaster sectionRaster() {
    field::MaterialRaster r;
    r.plane = field::RasterPlane::Vertical;
    r.grid = Grid2D{0.0, -30.0, 20.0, 0.5, 30, 40, "EPSG:28992"};
    r.materials.add({"klei", "3", Rgb{0, 146, 0}});
    r.materials.add({"zand fijn", "5", std::nullopt});
    r.materials.add({"veen", "1", std::nullopt});
    r.materials.add({"grind", "8", std::nullopt}); // never used: not in the legend
    r.path = {{0, 0}, {300, 0}, {300, 300}};
    for (std::uint32_t j = 0; j < 40; ++j)
        for (std::uint32_t i = 0; i < 30; ++i)
            r.values.push_back(j >= 36 ? 0 : j < 10 + i / 3 ? 2 : (i + j) % 7 == 0 ? 3 : 1);
    return r;
}

struct Decoded {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    Rgb at(int x, int y) const {
        auto* p = &rgb[3 * (std::size_t(y) * width + x)];
        return {p[0], p[1], p[2]};
    }
};

Decoded decode(const std::filesystem::path& file) {
    OIIO::ImageBuf buf(file.string());
    EXPECT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) << buf.geterror();
    Decoded d{buf.spec().width, buf.spec().height, {}};
    EXPECT_EQ(buf.spec().nchannels, 3);
    d.rgb.resize(std::size_t(d.width) * d.height * 3);
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, d.rgb.data());
    return d;
}

TEST(MaterialPngTest, theBareRasterIsTrueToScaleAndTopUp) {
    test::TempDir dir("png");
    const auto r = sectionRaster();
    writeMaterialPng(r, dir / "s.png", opts(2, 10, false));
    auto d = decode(dir / "s.png");
    // 30 columns x 2 px; 40 rows of 0.5 m per 20 m column: 40 * 2 * 0.025 * 10 = 20 px.
    ASSERT_EQ(d.width, 60);
    ASSERT_EQ(d.height, 20);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const auto i = std::uint32_t(x / 2);
            const auto j = std::uint32_t(39 - (y * 2 + 1)); // pixel centre rows 2y + 1 from the top
            ASSERT_EQ(d.at(x, y), materialDisplayColour(r.materials, r.at(i, j))) << x << " " << y;
        }
    EXPECT_EQ(d.at(0, 0), (Rgb{255, 255, 255})); // unknown at the top is white
}

TEST(MaterialPngTest, paletteUsesTableColoursThenTheFixedPalette) {
    const auto r = sectionRaster();
    EXPECT_EQ(materialDisplayColour(r.materials, 1), (Rgb{0, 146, 0}));
    EXPECT_EQ(materialDisplayColour(r.materials, 2), (Rgb{0x1f, 0x78, 0xb4}));
    EXPECT_EQ(materialDisplayColour(r.materials, 13), paletteColour(12));
    EXPECT_NE(paletteColour(12), paletteColour(0)); // past Paired the palette goes on
    EXPECT_EQ(materialDisplayColour(r.materials, 0), (Rgb{255, 255, 255}));
}

/// CIELAB (D65) of an sRGB colour, written out here so the test does not trust the palette's.
std::array<double, 3> lab(Rgb c) {
    auto lin = [](int v) {
        const double u = v / 255.0;
        return u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4);
    };
    const double r = lin(c.r), g = lin(c.g), b = lin(c.b);
    const double xyz[3] = {(0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047,
                           0.2126729 * r + 0.7151522 * g + 0.0721750 * b,
                           (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883};
    double f[3];
    for (int k = 0; k < 3; ++k)
        f[k] = xyz[k] > 216.0 / 24389.0 ? std::cbrt(xyz[k]) : (24389.0 / 27.0 * xyz[k] + 16.0) / 116.0;
    return {116.0 * f[1] - 16.0, 500.0 * (f[0] - f[1]), 200.0 * (f[1] - f[2])};
}

double deltaE(Rgb p, Rgb q) {
    const auto a = lab(p), b = lab(q);
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Models with more than 12 materials (the REGIS layer model has 20) need more colours than
// Paired: every one of 256 ids gets its own, clearly apart from the others and from white.
TEST(MaterialPngTest, thePaletteKeepsPairedThenGivesEveryIdItsOwnColour) {
    EXPECT_EQ(paletteColour(0), (Rgb{0xa6, 0xce, 0xe3}));
    EXPECT_EQ(paletteColour(11), (Rgb{0xb1, 0x59, 0x28}));
    MaterialTable none;
    for (int k = 0; k < 256; ++k)
        none.add({"m" + std::to_string(k), std::to_string(k), std::nullopt});
    double first40 = 1e9, all = 1e9, fromWhite = 1e9;
    for (MaterialId i = 1; i <= 256; ++i) {
        const Rgb a = materialDisplayColour(none, i);
        EXPECT_EQ(a, paletteColour(i - 1u));
        fromWhite = std::min(fromWhite, deltaE(a, {255, 255, 255}));
        for (MaterialId j = 1; j < i; ++j) {
            const double d = deltaE(a, materialDisplayColour(none, j));
            all = std::min(all, d);
            if (i <= 40) first40 = std::min(first40, d);
        }
    }
    EXPECT_GT(first40, 20.0);
    EXPECT_GT(all, 12.0);
    EXPECT_GT(fromWhite, 10.0); // unknown is white
    EXPECT_EQ(paletteColour(kPaletteSize + 5), paletteColour(5)); // repeats only past 256
}

TEST(MaterialPngTest, theLegendShowsExactlyThePresentMaterials) {
    test::TempDir dir("png");
    const auto r = sectionRaster();
    writeMaterialPng(r, dir / "s.png", opts(4, 20));
    writeMaterialPng(r, dir / "again.png", opts(4, 20));
    EXPECT_EQ(test::readFile(dir / "s.png"), test::readFile(dir / "again.png"));
    auto d = decode(dir / "s.png");
    EXPECT_GT(d.width, 120 + 100); // raster plus margins and legend
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            auto c = d.at(x, y);
            colours.insert({c.r, c.g, c.b});
        }
    for (MaterialId id = 1; id <= 3; ++id) {
        auto c = materialDisplayColour(r.materials, id);
        EXPECT_TRUE(colours.count({c.r, c.g, c.b})) << id;
    }
    auto absent = materialDisplayColour(r.materials, 4);
    EXPECT_FALSE(colours.count({absent.r, absent.g, absent.b}));
    EXPECT_TRUE(colours.count({40, 40, 40})); // frame and text ink
}

TEST(MaterialPngTest, aSliceAndAOneCellRaster) {
    test::TempDir dir("png");
    field::MaterialRaster s;
    s.grid = Grid2D{155000, 463000, 100, 100, 1, 1, "EPSG:28992"};
    s.materials.add({"klei", "3", std::nullopt});
    s.values = {1};
    s.height = -12.5;
    writeMaterialPng(s, dir / "one.png", opts(4, 1, false));
    auto d = decode(dir / "one.png");
    EXPECT_EQ(d.width, 4);
    EXPECT_EQ(d.height, 4);
    writeMaterialPng(s, dir / "one-legend.png");
    EXPECT_GT(decode(dir / "one-legend.png").width, 4);
}

TEST(MaterialPngTest, badRastersAndOptionsAreRefused) {
    test::TempDir dir("png");
    auto r = sectionRaster();
    EXPECT_THROW(writeMaterialPng(r, dir / "x.png", opts(4, 0)), ValueError);
    EXPECT_THROW(writeMaterialPng(r, dir / "x.png", opts(1000)), ValueError);
    r.values[5] = 77;
    EXPECT_THROW(writeMaterialPng(r, dir / "x.png"), ValueError);
    r.values.pop_back();
    EXPECT_THROW(writeMaterialPng(r, dir / "x.png"), ValueError);
    EXPECT_THROW(writeMaterialPng(field::MaterialRaster{}, dir / "x.png"), ValueError);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
    EXPECT_THROW(writeMaterialPng(sectionRaster(), dir / "no" / "x.png"), IoError);
}

} // namespace
} // namespace strata::io
