// The automatic pixel scale of material PNGs: small slices and sections are enlarged by a whole
// number to at least kMinPngSidePx on the longer side, each cell a block of one colour.

#include "strata/io/image/ImageRead.hpp"
#include "strata/io/image/MaterialPng.hpp"

#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

MaterialPngOptions bare(double exaggeration = 1.0) {
    MaterialPngOptions o; // pixelScale 0: automatic
    o.verticalExaggeration = exaggeration;
    o.legend = false;
    return o;
}

Rgb pixel(const RgbaPixels& img, std::uint32_t x, std::uint32_t y) {
    const auto* p = &img.rgba[4 * (std::size_t(y) * img.width + x)];
    return {p[0], p[1], p[2]};
}

// A raster of nx x ny cells of dx x dy holding four materials in a pattern no scale preserves
// by accident.
field::MaterialRaster patterned(field::RasterPlane plane, std::uint32_t nx, std::uint32_t ny,
                                double dx, double dy) {
    field::MaterialRaster r;
    r.plane = plane;
    r.grid = Grid2D{0.0, 0.0, dx, dy, nx, ny, "EPSG:28992"};
    for (const char* n : {"klei", "zand", "veen", "grind"})
        r.materials.add({n, n, std::nullopt});
    for (std::uint32_t j = 0; j < ny; ++j)
        for (std::uint32_t i = 0; i < nx; ++i)
            r.values.push_back(MaterialId((i * 7 + j * 3 + (i * j) % 5) % 5));
    if (plane == field::RasterPlane::Vertical) r.path = {{0, 0}, {dx * nx, 0}};
    return r;
}

// A slice of the sample's 80 x 60 cells: 10 x 10 pixels a cell, 800 x 600 in all, every block
// one colour, that of its cell.
TEST(MaterialPngScaleTest, aSmallSliceBecomesBlocksOfWholePixels) {
    test::TempDir dir("png-scale");
    const auto r = patterned(field::RasterPlane::Horizontal, 80, 60, 100, 100);
    EXPECT_EQ(autoPixelScale(r), 10u);
    writeMaterialPng(r, dir / "s.png", bare());
    const auto img = readImageRgba(dir / "s.png");
    ASSERT_EQ(img.width, 800u);
    ASSERT_EQ(img.height, 600u);
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x)
            ASSERT_EQ(pixel(img, x, y),
                      materialDisplayColour(r.materials, r.at(x / 10, 59 - y / 10)))
                << x << " " << y;
}

// A section of 6 columns (a 3 x 2 cell layer model) and 40 rows of 0.5 m per 50 m column at
// exaggeration 10: the width is the longer side, 6 x 134 = 804 pixels; rows are nearest
// neighbour (each pixel the row under its centre), columns whole blocks of 134.
TEST(MaterialPngScaleTest, aNarrowSectionIsWidenedByAWholeFactor) {
    test::TempDir dir("png-scale");
    const auto r = patterned(field::RasterPlane::Vertical, 6, 40, 50, 0.5);
    EXPECT_EQ(autoPixelScale(r, 10), 134u);
    writeMaterialPng(r, dir / "s.png", bare(10));
    const auto img = readImageRgba(dir / "s.png");
    ASSERT_EQ(img.width, 804u);
    ASSERT_EQ(img.height, 536u); // round(40 * 134 * 0.01 * 10)
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) {
            const auto fromTop = std::uint32_t((y + 0.5) * 40 / img.height);
            ASSERT_EQ(pixel(img, x, y),
                      materialDisplayColour(r.materials, r.at(x / 134, 39 - fromTop)))
                << x << " " << y;
        }
}

// The longer side decides: a tall section at strong exaggeration is enlarged less, and a raster
// already large is kept at one pixel per column; a given scale is used as given.
TEST(MaterialPngScaleTest, largeRastersAndGivenScalesAreKept) {
    const auto tall = patterned(field::RasterPlane::Vertical, 10, 100, 50, 0.5);
    EXPECT_EQ(autoPixelScale(tall, 40), 20u); // height 100 * 0.01 * 40 = 40 px a unit of scale
    EXPECT_EQ(autoPixelScale(tall, 1), 80u);  // now the width (10 px) is the longer side
    const auto big = patterned(field::RasterPlane::Horizontal, 900, 20, 1, 1);
    EXPECT_EQ(autoPixelScale(big), 1u);
    test::TempDir dir("png-scale");
    auto o = bare();
    o.pixelScale = 3;
    const auto small = patterned(field::RasterPlane::Horizontal, 80, 60, 100, 100);
    writeMaterialPng(small, dir / "g.png", o);
    EXPECT_EQ(readImageRgba(dir / "g.png").width, 240u);
    // With the legend the framed image holds the whole enlarged raster.
    writeMaterialPng(small, dir / "l.png");
    const auto framed = readImageRgba(dir / "l.png");
    EXPECT_GT(framed.width, 800u);
    EXPECT_GT(framed.height, 600u);
}

} // namespace
} // namespace strata::io
