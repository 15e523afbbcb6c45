// Preview PNGs: the rendered pixels, then a legend box and a scale bar on top.

#include "strata/io/image/PreviewPng.hpp"

#include "io/image/PngCanvas.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace strata::io {

namespace {
using detail::PngCanvas;
using detail::TextAnchor;

constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kPanel{255, 255, 255};
constexpr int kTextPx = 13;
constexpr int kLine = 18;
constexpr int kSwatch = 12;
constexpr int kPad = 6;

// The legend box in its corner; left out of an image too small to hold it.
void drawLegend(PngCanvas& c, const std::vector<LegendEntry>& legend, LegendCorner corner) {
    const auto [w, h] = legendBoxSize(legend);
    if (w + 2 * kPad > c.width() || h + 2 * kPad > c.height()) return;
    const int x = corner == LegendCorner::TopLeft ? kPad : c.width() - w - kPad;
    const int y = corner == LegendCorner::BottomRight ? c.height() - h - kPad : kPad;
    c.fill(x, y, w, h, kPanel);
    c.outline(x, y, w, h, kInk);
    for (std::size_t k = 0; k < legend.size(); ++k) {
        const int ly = y + kPad + kLine * int(k);
        c.fill(x + kPad, ly + 2, kSwatch, kSwatch, legend[k].colour);
        c.outline(x + kPad, ly + 2, kSwatch, kSwatch, kInk);
        c.text(x + 2 * kPad + kSwatch, ly + kSwatch, legend[k].label, kTextPx, kInk,
               TextAnchor::Left);
    }
}

// The scale bar in the bottom-left corner; left out of an image too small to hold it.
void drawScaleBar(PngCanvas& c, const PreviewAnnotations& a) {
    const int len = int(std::lround(a.scaleBarPixels));
    const int x = 2 * kPad, y = c.height() - 2 * kPad - (a.caption.empty() ? 0 : kLine) - 12;
    const std::string label = shortestDecimal(a.scaleBarMetres) + " m";
    const int textW = detail::textExtent(label, kTextPx).width;
    const int capW = a.caption.empty() ? 0 : detail::textExtent(a.caption, kTextPx).width;
    if (std::max(len + textW + 3 * kPad, capW + 2 * kPad) + x > c.width() ||
        y - kLine - 2 < 0)
        return;
    c.fill(x - kPad, y - kLine - 2, std::max({len + textW + 3 * kPad, capW + 2 * kPad}),
           kLine + 14 + (a.caption.empty() ? 0 : kLine) + 4, kPanel);
    c.fill(x, y, len, 4, kInk);
    c.fill(x, y - 6, 2, 10, kInk);
    c.fill(x + len - 2, y - 6, 2, 10, kInk);
    c.text(x + len + kPad, y + 5, label, kTextPx, kInk, TextAnchor::Left);
    if (!a.caption.empty()) c.text(x, y + 6 + kLine, a.caption, kTextPx, kInk, TextAnchor::Left);
}
} // namespace

std::pair<int, int> legendBoxSize(const std::vector<LegendEntry>& legend) {
    int textW = 0;
    for (const auto& e : legend) textW = std::max(textW, detail::textExtent(e.label, kTextPx).width);
    return {kPad * 3 + kSwatch + textW, kPad * 2 + kLine * int(legend.size())};
}

double roundScaleLength(double maxMetres) {
    if (!(maxMetres > 0.0) || !std::isfinite(maxMetres)) return 0.0;
    const double p = std::pow(10.0, std::floor(std::log10(maxMetres)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= maxMetres) return m * p;
    return p;
}

void writePreviewPng(std::span<const std::uint8_t> rgba, std::uint32_t width,
                     std::uint32_t height, const std::filesystem::path& path,
                     const PreviewAnnotations& annotations) {
    if (width == 0 || height == 0 || rgba.size() != std::size_t(width) * height * 4)
        throw ValueError(path.string() + ": preview image of " + std::to_string(width) + "x" +
                         std::to_string(height) + " pixels needs " +
                         std::to_string(std::size_t(width) * height * 4) + " bytes, got " +
                         std::to_string(rgba.size()));
    PngCanvas canvas(int(width), int(height), 4);
    std::memcpy(canvas.data(), rgba.data(), rgba.size());
    if (!annotations.legend.empty())
        drawLegend(canvas, annotations.legend, annotations.legendCorner);
    if (annotations.scaleBarMetres > 0.0 && annotations.scaleBarPixels >= 1.0)
        drawScaleBar(canvas, annotations);
    AtomicFile out(path);
    canvas.writePng(out.tempPath(), path);
    out.commit();
}

void writeDepthPng(std::span<const float> depth, std::uint32_t width, std::uint32_t height,
                   const std::filesystem::path& path) {
    if (width == 0 || height == 0 || depth.size() != std::size_t(width) * height)
        throw ValueError(path.string() + ": depth image size mismatch");
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float d : depth)
        if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
    std::vector<std::uint16_t> grey(depth.size(), 0);
    const double span = hi > lo ? double(hi) - lo : 1.0;
    for (std::size_t k = 0; k < depth.size(); ++k)
        if (std::isfinite(depth[k]))
            grey[k] = std::uint16_t(1 + std::lround((double(depth[k]) - lo) / span * 65534.0));
    OIIO::ImageBuf buf(OIIO::ImageSpec(int(width), int(height), 1, OIIO::TypeDesc::UINT16),
                       grey.data());
    AtomicFile out(path);
    if (!buf.write(out.tempPath().string(), OIIO::TypeDesc::UINT16, "png"))
        throw IoError(path.string() + ": cannot write the depth PNG (" + buf.geterror() + ")");
    out.commit();
}

} // namespace strata::io
