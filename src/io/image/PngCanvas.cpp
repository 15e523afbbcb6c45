// The drawing canvas of the PNG writers: pixels in a std::vector, text and file output through
// OpenImageIO (the only place that sees it).

#include "io/image/PngCanvas.hpp"

#include "strata/util/Error.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <filesystem>

namespace strata::io::detail {

namespace {

/// DejaVu Sans as Debian installs it (fonts-dejavu-core); else let OpenImageIO search its
/// font path for the same family.
const std::string& fontName() {
    static const std::string name = [] {
        const std::filesystem::path debian = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
        std::error_code ec;
        return std::filesystem::exists(debian, ec) ? debian.string() : std::string("DejaVuSans");
    }();
    return name;
}

[[noreturn]] void noFont() {
    throw UnsupportedError("cannot draw the legend text: OpenImageIO found no usable font "
                           "(DejaVu Sans); install the Debian package fonts-dejavu-core, or "
                           "write the image without a legend");
}

OIIO::ImageSpec rgbSpec(int width, int height, int channels) {
    return OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::UINT8);
}

} // namespace

TextExtent textExtent(const std::string& text, int sizePx) {
    OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, sizePx, fontName());
    if (!r.defined())
        noFont();
    return {r.width(), r.height()};
}

PngCanvas::PngCanvas(int width, int height, int channels)
    : m_width(width), m_height(height), m_channels(channels == 4 ? 4 : 3),
      m_rgb(std::size_t(width) * std::size_t(height) * std::size_t(m_channels), 255) {}

void PngCanvas::fill(int x, int y, int w, int h, Rgb c) {
    const int x1 = std::min(m_width, x + w), y1 = std::min(m_height, y + h);
    for (int yy = std::max(0, y); yy < y1; ++yy)
        for (int xx = std::max(0, x); xx < x1; ++xx)
            set(xx, yy, c);
}

void PngCanvas::outline(int x, int y, int w, int h, Rgb c) {
    fill(x, y, w, 1, c);
    fill(x, y + h - 1, w, 1, c);
    fill(x, y, 1, h, c);
    fill(x + w - 1, y, 1, h, c);
}

void PngCanvas::text(int x, int y, const std::string& text, int sizePx, Rgb c, TextAnchor anchor) {
    // Wraps the canvas's own pixels: render_text blends straight into them.
    OIIO::ImageBuf buf(rgbSpec(m_width, m_height, m_channels), m_rgb.data());
    const float colour[4] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
    const auto align = anchor == TextAnchor::Left     ? OIIO::ImageBufAlgo::TextAlignX::Left
                       : anchor == TextAnchor::Centre ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                      : OIIO::ImageBufAlgo::TextAlignX::Right;
    // One thread: the glyph blending is tiny, and a fixed thread count keeps bytes stable.
    if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, sizePx, fontName(),
                                         OIIO::cspan<float>(colour, m_channels), align,
                                         OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, {}, 1))
        noFont();
}

void PngCanvas::writePng(const std::filesystem::path& file,
                         const std::filesystem::path& displayName) const {
    OIIO::ImageBuf buf(rgbSpec(m_width, m_height, m_channels),
                       const_cast<std::uint8_t*>(m_rgb.data()));
    if (!buf.write(file.string(), OIIO::TypeDesc::UINT8, "png"))
        throw IoError(displayName.string() + ": cannot write the PNG image (" + buf.geterror() +
                      ")");
}

} // namespace strata::io::detail
