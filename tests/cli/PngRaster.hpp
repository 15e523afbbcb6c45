#pragma once
// Reading the raster part back out of a framed slice or section PNG (writeMaterialPng with a
// legend): the frame is the longest run of ink pixels, and each image pixel inside it shows
// the raster cell under its centre.

#include "strata/core/MaterialTable.hpp"
#include "strata/io/image/ImageRead.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>
#include <string>

#include <gtest/gtest.h>

namespace strata::test {

/// A framed PNG read back, with the pixel rectangle of the raster inside the frame.
struct FramedPng {
    io::RgbaPixels image;
    int x = 0, y = 0;          ///< top-left pixel of the raster
    int width = 0, height = 0; ///< raster size, pixels

    /// Colour of image pixel (px, py).
    Rgb at(int px, int py) const {
        const auto* p = &image.rgba[4 * (std::size_t(py) * image.width + std::size_t(px))];
        return {p[0], p[1], p[2]};
    }
    /// The raster cell (column i from the west or path start, row j from the bottom) that
    /// raster pixel (px, py) shows, for a raster of nx x ny cells: the one under its centre.
    std::pair<std::uint32_t, std::uint32_t> cellOf(int px, int py, std::uint32_t nx,
                                                   std::uint32_t ny) const {
        const auto i = std::min<std::uint32_t>(nx - 1, std::uint32_t((px + 0.5) * nx / width));
        const auto fromTop =
            std::min<std::uint32_t>(ny - 1, std::uint32_t((py + 0.5) * ny / height));
        return {i, ny - 1 - fromTop};
    }
};

/// The frame's ink colour (MaterialPng.cpp kInk).
inline bool isInk(const FramedPng& f, int px, int py) {
    const Rgb c = f.at(px, py);
    return c.r == 40 && c.g == 40 && c.b == 40;
}

/// Read a framed PNG and find its raster: the frame's top-left corner is the ink pixel with
/// the longest ink runs both rightwards and downwards (axis ticks, text and legend swatches are
/// far shorter, and a tick may extend an edge but never both). Fails the test if the frame is
/// not a closed rectangle.
inline FramedPng readFramedPng(const std::filesystem::path& path) {
    FramedPng f{io::readImageRgba(path)};
    const int w = int(f.image.width), h = int(f.image.height);
    // Lengths of the ink runs starting at each pixel, to the right and downwards.
    std::vector<int> right(std::size_t(w) * h, 0), down(std::size_t(w) * h, 0);
    for (int py = h; py-- > 0;)
        for (int px = w; px-- > 0;) {
            if (!isInk(f, px, py)) continue;
            const auto u = std::size_t(py) * w + px;
            right[u] = 1 + (px + 1 < w ? right[u + 1] : 0);
            down[u] = 1 + (py + 1 < h ? down[u + w] : 0);
        }
    std::size_t corner = 0;
    for (std::size_t u = 0; u < right.size(); ++u)
        if (std::min(right[u], down[u]) > std::min(right[corner], down[corner])) corner = u;
    const int cx = int(corner % w), cy = int(corner / w);
    const int fw = right[corner], fh = down[corner];
    f.x = cx + 1;
    f.y = cy + 1;
    f.width = fw - 2;
    f.height = fh - 2;
    EXPECT_GT(f.width, 0) << path;
    EXPECT_GT(f.height, 0) << path;
    for (int px = cx; px < cx + fw; ++px)
        EXPECT_TRUE(isInk(f, px, cy + fh - 1)) << path << ": frame bottom at " << px;
    for (int py = cy; py < cy + fh; ++py)
        EXPECT_TRUE(isInk(f, cx + fw - 1, py)) << path << ": frame right at " << py;
    return f;
}

/// Count of raster pixels of `f` whose colour differs from `colourOf(i, j)` of the cell they
/// show (an nx x ny raster); reports the first few.
inline std::uint64_t wrongPixels(const FramedPng& f, std::uint32_t nx, std::uint32_t ny,
                                 const std::function<Rgb(std::uint32_t, std::uint32_t)>& colourOf) {
    std::uint64_t wrong = 0;
    for (int py = 0; py < f.height; ++py)
        for (int px = 0; px < f.width; ++px) {
            const auto [i, j] = f.cellOf(px, py, nx, ny);
            const Rgb want = colourOf(i, j), got = f.at(f.x + px, f.y + py);
            if (got == want) continue;
            if (++wrong <= 5)
                ADD_FAILURE() << "pixel (" << px << ", " << py << ") of cell (" << i << ", " << j
                              << "): " << int(got.r) << "," << int(got.g) << "," << int(got.b)
                              << " instead of " << int(want.r) << "," << int(want.g) << ","
                              << int(want.b);
        }
    return wrong;
}

} // namespace strata::test
