#pragma once
/// @file PreviewPng.hpp
/// @brief Rendered previews as PNG: 8-bit RGBA with a legend of material colours and a scale
/// bar drawn into the image, and depth images as 16-bit grey PNG.

#include "strata/core/MaterialTable.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace strata::io {

/// One line of a legend.
struct LegendEntry {
    std::string label; ///< e.g. "klei (3)"
    Rgb colour;        ///< swatch colour
};

/// Where a preview's legend box goes (the scale bar is always bottom left).
enum class LegendCorner { TopRight, TopLeft, BottomRight };

/// Width and height of the legend box for these entries, pixels.
std::pair<int, int> legendBoxSize(const std::vector<LegendEntry>& legend);

/// What is drawn over a preview.
struct PreviewAnnotations {
    std::vector<LegendEntry> legend; ///< the legend box; none when empty
    LegendCorner legendCorner = LegendCorner::TopRight; ///< where the legend box goes
    double scaleBarMetres = 0.0;     ///< length the bar stands for, metres; no bar when 0
    double scaleBarPixels = 0.0;     ///< its length in the image, pixels
    std::string caption;             ///< bottom-left line under the bar (e.g. "z x 10"), may be empty
};

/// Write `rgba` (width * height * 4 bytes, row 0 at the top) as an RGBA PNG with the
/// annotations drawn in DejaVu Sans (fonts-dejavu-core); a legend or scale bar that does not
/// fit the image is left out. The file appears only complete.
/// Throws ValueError for a size mismatch, UnsupportedError when annotations need a font that
/// cannot be loaded, IoError when the file cannot be written.
void writePreviewPng(std::span<const std::uint8_t> rgba, std::uint32_t width,
                     std::uint32_t height, const std::filesystem::path& path,
                     const PreviewAnnotations& annotations = {});

/// Write depths (width * height values, +inf for none) as a 16-bit grey PNG: 0 where nothing
/// was hit, 1 .. 65535 from the nearest to the farthest depth found (linear).
void writeDepthPng(std::span<const float> depth, std::uint32_t width, std::uint32_t height,
                   const std::filesystem::path& path);

/// A round scale-bar length (1, 2 or 5 times a power of ten) of at most `maxMetres`.
double roundScaleLength(double maxMetres);

} // namespace strata::io
