#pragma once
// Private to io/image: an 8-bit RGB canvas with rectangles and text (OpenImageIO), written as
// PNG. OpenImageIO types stay in PngCanvas.cpp.

#include "strata/core/MaterialTable.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace strata::io::detail {

/// Horizontal anchor of a text.
enum class TextAnchor { Left, Centre, Right };

/// Width and height of a text, pixels.
struct TextExtent {
    int width = 0;  ///< pixels
    int height = 0; ///< pixels, ascent + descent
};

/// An RGB or RGBA image, row 0 at the top; opaque white when made.
class PngCanvas {
  public:
    /// A white canvas of width x height pixels with 3 (RGB) or 4 (RGBA) channels.
    PngCanvas(int width, int height, int channels = 3);
    /// Width in pixels.
    int width() const { return m_width; }
    /// Height in pixels.
    int height() const { return m_height; }
    /// The pixels, channels() bytes each, row after row.
    std::uint8_t* data() { return m_rgb.data(); }
    /// 3 or 4.
    int channels() const { return m_channels; }
    /// Set one pixel, opaque (ignored outside the canvas).
    void set(int x, int y, Rgb c) {
        if (x < 0 || y < 0 || x >= m_width || y >= m_height)
            return;
        auto* p = &m_rgb[std::size_t(m_channels) * (std::size_t(y) * std::size_t(m_width) + std::size_t(x))];
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
        if (m_channels == 4) p[3] = 255;
    }
    /// Fill the rectangle [x, x + w) x [y, y + h).
    void fill(int x, int y, int w, int h, Rgb c);
    /// A one-pixel outline of the rectangle [x, x + w) x [y, y + h).
    void outline(int x, int y, int w, int h, Rgb c);
    /// Draw `text` with its baseline at y, anchored at x (UnsupportedError without a font).
    void text(int x, int y, const std::string& text, int sizePx, Rgb c, TextAnchor anchor);
    /// Write the canvas as PNG to `file` (errors name `displayName`).
    void writePng(const std::filesystem::path& file,
                  const std::filesystem::path& displayName) const;

  private:
    int m_width, m_height, m_channels;
    std::vector<std::uint8_t> m_rgb;
};

/// Size of `text` at `sizePx` (UnsupportedError naming the font package if none loads).
TextExtent textExtent(const std::string& text, int sizePx);

} // namespace strata::io::detail
