#pragma once
/// @file ImageRead.hpp
/// @brief Reading ordinary images (PNG, JPEG, anything OpenImageIO opens) as 8-bit RGBA.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace strata::io {

/// An 8-bit RGBA image, row 0 at the top.
struct RgbaPixels {
    std::uint32_t width = 0;        ///< pixels
    std::uint32_t height = 0;       ///< pixels
    std::vector<std::uint8_t> rgba; ///< 4 bytes per pixel
};

/// Read the first subimage of `path` as 8-bit RGBA (grey is replicated, a missing alpha is
/// opaque). Throws IoError naming the file when it cannot be opened or decoded, ValueError
/// for an image over 16384 pixels on a side (larger than any GL texture of the renderer).
RgbaPixels readImageRgba(const std::filesystem::path& path);

} // namespace strata::io
