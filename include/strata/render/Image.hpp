#pragma once
/// @file Image.hpp
/// @brief The two stages of a preview: the ray pass (premultiplied colour, opacity and depth
/// per pixel) and the shaded 8-bit RGBA image; and how two images are compared.

#include <cstdint>
#include <vector>

namespace strata::render {

/// What the rays found, before shading. Row 0 is the top row of the image.
struct RayBuffers {
    std::uint32_t width = 0;  ///< pixels
    std::uint32_t height = 0; ///< pixels
    std::vector<float> rgba;  ///< 4 per pixel: colour premultiplied by opacity, then opacity, 0..1
    /// Per pixel: distance from the eye along the ray to the first visible material, local
    /// metres; +inf where the ray met nothing visible.
    std::vector<float> depth;
};

/// A finished image: 8-bit RGBA, row 0 at the top, plus the depth of RayBuffers.
struct RenderedImage {
    std::uint32_t width = 0;          ///< pixels
    std::uint32_t height = 0;         ///< pixels
    std::vector<std::uint8_t> rgba;   ///< 4 bytes per pixel
    std::vector<float> depth;         ///< per pixel, as in RayBuffers
};

/// How far one image is from another (RGB channels, 8-bit units).
struct ImageDifference {
    double rmse = 0.0;          ///< root mean square error, 0..255
    double psnrDb = 0.0;        ///< peak signal-to-noise ratio, dB (+inf for equal images)
    double shareOff2 = 0.0;     ///< share of pixels with a channel off by more than 2/255, 0..1
};

/// Compare two images of the same size (throws ValueError for different sizes).
ImageDifference compareImages(const RenderedImage& a, const RenderedImage& b);

} // namespace strata::render
