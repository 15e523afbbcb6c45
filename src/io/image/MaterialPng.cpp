// Slices and sections as PNG: the raster scaled to true proportions (times the vertical
// exaggeration), framed, with tick labels, a title and a legend of the materials present.

#include "strata/io/image/MaterialPng.hpp"

#include "io/image/PngCanvas.hpp"

#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

namespace strata::io {

namespace {

using detail::PngCanvas;
using detail::TextAnchor;

constexpr Rgb kInk{40, 40, 40};
constexpr Rgb kFaint{150, 150, 150};
constexpr int kTitlePx = 15, kLabelPx = 12, kTickLen = 5, kGap = 8, kSwatchW = 26, kSwatchH = 14;
constexpr int kLegendLine = 20;

/// `value` with `decimals` digits after the point, locale-independent; "-0" becomes "0".
std::string fixed(double value, int decimals) {
    char buf[64];
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals))
        value = 0.0;
    auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    return std::string(buf, r.ptr);
}

/// Ticks on [lo, hi]: a step of 1, 2 or 5 times a power of ten giving about six of them.
struct Ticks {
    double first = 0, step = 1;
    int count = 0, decimals = 0;
};
Ticks niceTicks(double lo, double hi) {
    Ticks t;
    const double raw = (hi - lo) / 6.0;
    if (!(raw > 0.0))
        return t;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    t.step = raw <= mag ? mag : raw <= 2 * mag ? 2 * mag : raw <= 5 * mag ? 5 * mag : 10 * mag;
    t.first = std::ceil(lo / t.step - 1e-9) * t.step;
    t.count = int(std::floor((hi - t.first) / t.step + 1e-9)) + 1;
    t.decimals = std::max(0, -int(std::floor(std::log10(t.step) + 1e-9)));
    return t;
}

/// Pixel sizes of the raster part.
struct RasterPx {
    int width = 0, height = 0;
};

RasterPx rasterPixels(const field::MaterialRaster& r, const MaterialPngOptions& o,
                      const std::filesystem::path& path) {
    const std::string where = path.string() + ": cannot write the PNG image: ";
    if (r.grid.nx == 0 || r.grid.ny == 0)
        throw ValueError(where + "the raster has no cells");
    if (r.values.size() != r.grid.cellCount())
        throw ValueError(where + "the raster holds " + std::to_string(r.values.size()) +
                         " values for " + std::to_string(r.grid.cellCount()) + " cells");
    if (!(o.verticalExaggeration > 0.0) || !std::isfinite(o.verticalExaggeration))
        throw ValueError(where + "vertical exaggeration " +
                         shortestDecimal(o.verticalExaggeration) + " must be a positive number");
    for (MaterialId id : r.values)
        if (!r.materials.contains(id))
            throw ValueError(where + "material id " + std::to_string(id) +
                             " is not in the raster's material table");
    const double exaggeration =
        r.plane == field::RasterPlane::Vertical ? o.verticalExaggeration : 1.0;
    const std::uint32_t scale =
        o.pixelScale ? o.pixelScale : autoPixelScale(r, o.verticalExaggeration);
    const double w = double(r.grid.nx) * scale;
    const double h = std::max(
        1.0, std::round(double(r.grid.ny) * scale * (r.grid.dy / r.grid.dx) * exaggeration));
    if (w > kMaxPngSidePx || h > kMaxPngSidePx)
        throw ValueError(where + "the raster would be " + shortestDecimal(w) + " x " +
                         shortestDecimal(h) + " pixels, more than " +
                         std::to_string(kMaxPngSidePx) +
                         " on a side; give a smaller pixel scale or exaggeration");
    return {int(w), int(h)};
}

/// Paint the raster with its top-left corner at (x0, y0): each pixel takes the cell under its
/// centre.
void paintRaster(PngCanvas& c, const field::MaterialRaster& r, RasterPx px, int x0, int y0) {
    std::vector<Rgb> colours(r.materials.size());
    for (std::size_t id = 0; id < colours.size(); ++id)
        colours[id] = materialDisplayColour(r.materials, MaterialId(id));
    const std::uint32_t nx = r.grid.nx, ny = r.grid.ny;
    for (int y = 0; y < px.height; ++y) {
        const auto fromTop = std::min<std::uint32_t>(
            ny - 1, std::uint32_t((y + 0.5) * double(ny) / double(px.height)));
        const std::uint32_t j = ny - 1 - fromTop;
        for (int x = 0; x < px.width; ++x) {
            const auto i = std::min<std::uint32_t>(
                nx - 1, std::uint32_t((x + 0.5) * double(nx) / double(px.width)));
            c.set(x0 + x, y0 + y, colours[r.at(i, j)]);
        }
    }
}

std::string defaultTitle(const field::MaterialRaster& r, const MaterialPngOptions& o) {
    if (r.plane == field::RasterPlane::Horizontal)
        return "Horizontal slice at " + shortestDecimal(r.height) + " m";
    std::string t = "Vertical section, " + fixed(r.grid.nx * r.grid.dx, 1) + " m along " +
                    std::to_string(r.path.size()) + " points";
    if (o.verticalExaggeration != 1.0)
        t += ", vertical exaggeration " + shortestDecimal(o.verticalExaggeration) + "x";
    return t;
}

/// The legend entries: materials present in id order, unknown last if present.
std::vector<MaterialId> presentMaterials(const field::MaterialRaster& r) {
    std::vector<bool> seen(r.materials.size(), false);
    for (MaterialId id : r.values)
        seen[id] = true;
    std::vector<MaterialId> out;
    for (std::size_t id = 1; id < seen.size(); ++id)
        if (seen[id])
            out.push_back(MaterialId(id));
    if (seen[0])
        out.push_back(kUnknownMaterial);
    return out;
}

std::string legendName(const field::MaterialRaster& r, MaterialId id) {
    if (id == kUnknownMaterial)
        return "unknown / no data";
    const auto& m = r.materials.at(id);
    std::string name = m.name.empty() ? "material " + std::to_string(id) : m.name;
    if (!m.code.empty() && m.code != m.name)
        name += " (" + m.code + ")";
    return name;
}

/// Frame layout: margins around the raster, pixels.
struct Layout {
    int left = 0, top = 0, bottom = 0, legendLeft = 0, width = 0, height = 0;
};

void drawAxes(PngCanvas& c, const field::MaterialRaster& r, RasterPx px, const Layout& l) {
    const bool section = r.plane == field::RasterPlane::Vertical;
    const double x0 = r.grid.x0, x1 = x0 + r.grid.nx * r.grid.dx;
    const double y0 = r.grid.y0, y1 = y0 + r.grid.ny * r.grid.dy;
    const int bottom = l.top + px.height;
    const Ticks tx = niceTicks(x0, x1), ty = niceTicks(y0, y1);
    const int labelH = detail::textExtent("0", kLabelPx).height;
    for (int k = 0; k < tx.count; ++k) {
        const double v = tx.first + k * tx.step;
        const int x = l.left + int(std::lround((v - x0) / (x1 - x0) * px.width));
        c.fill(x, bottom, 1, kTickLen, kInk);
        c.text(x, bottom + kTickLen + labelH + 1, fixed(v, tx.decimals), kLabelPx, kInk,
               TextAnchor::Centre);
    }
    for (int k = 0; k < ty.count; ++k) {
        const double v = ty.first + k * ty.step;
        const int y = bottom - int(std::lround((v - y0) / (y1 - y0) * px.height));
        c.fill(l.left - kTickLen, y, kTickLen, 1, kInk);
        c.text(l.left - kTickLen - 3, y + labelH / 2, fixed(v, ty.decimals), kLabelPx, kInk,
               TextAnchor::Right);
    }
    // Bends of a section's path, marked on the top edge.
    if (section && r.path.size() > 2) {
        double s = 0.0;
        for (std::size_t k = 1; k + 1 < r.path.size(); ++k) {
            s += std::hypot(r.path[k].x - r.path[k - 1].x, r.path[k].y - r.path[k - 1].y);
            const int x = l.left + int(std::lround((s - x0) / (x1 - x0) * px.width));
            c.fill(x, l.top - kTickLen - 1, 1, kTickLen, kFaint);
            c.fill(x, l.top, 1, px.height, Rgb{110, 110, 110});
        }
    }
    c.outline(l.left - 1, l.top - 1, px.width + 2, px.height + 2, kInk);
    c.text(l.left + px.width / 2, bottom + kTickLen + 2 * labelH + 12,
           section ? "distance along the section (m)"
                   : "x (" + (r.grid.srs.empty() ? std::string("map units") : r.grid.srs) + ")",
           kLabelPx, kInk, TextAnchor::Centre);
    c.text(l.left - kTickLen - 3, l.top - 8, section ? "height (m)" : "y", kLabelPx, kInk,
           TextAnchor::Right);
}

void drawLegend(PngCanvas& c, const field::MaterialRaster& r, const std::vector<MaterialId>& ids,
                const Layout& l) {
    int y = l.top + 12;
    c.text(l.legendLeft, y, "Materials", kLabelPx + 1, kInk, TextAnchor::Left);
    y += 10;
    for (MaterialId id : ids) {
        c.fill(l.legendLeft, y, kSwatchW, kSwatchH, materialDisplayColour(r.materials, id));
        c.outline(l.legendLeft, y, kSwatchW, kSwatchH, kInk);
        c.text(l.legendLeft + kSwatchW + kGap, y + kSwatchH - 2, legendName(r, id), kLabelPx, kInk,
               TextAnchor::Left);
        y += kLegendLine;
    }
}

PngCanvas framedImage(const field::MaterialRaster& r, const MaterialPngOptions& o, RasterPx px) {
    const auto ids = presentMaterials(r);
    int nameWidth = detail::textExtent("Materials", kLabelPx + 1).width;
    for (MaterialId id : ids)
        nameWidth = std::max(nameWidth, kSwatchW + kGap +
                                            detail::textExtent(legendName(r, id), kLabelPx).width);
    const Ticks ty = niceTicks(r.grid.y0, r.grid.y0 + r.grid.ny * r.grid.dy);
    int tickWidth = detail::textExtent("height (m)", kLabelPx).width;
    for (int k = 0; k < ty.count; ++k)
        tickWidth = std::max(
            tickWidth,
            detail::textExtent(fixed(ty.first + k * ty.step, ty.decimals), kLabelPx).width);
    const std::string title = o.title.empty() ? defaultTitle(r, o) : o.title;
    const auto titleSize = detail::textExtent(title, kTitlePx);
    const int labelH = detail::textExtent("0", kLabelPx).height;
    Layout l;
    l.left = kGap + tickWidth + kTickLen + 6;
    l.top = kGap + titleSize.height + 14 + labelH;
    l.bottom = kTickLen + 2 * labelH + 22;
    l.legendLeft = l.left + px.width + 3 * kGap;
    const int legendHeight = 24 + int(ids.size()) * kLegendLine;
    l.width = std::max(l.legendLeft + nameWidth + 2 * kGap, l.left + titleSize.width + kGap);
    l.height = l.top + std::max(px.height, legendHeight) + l.bottom;
    PngCanvas c(l.width, l.height);
    paintRaster(c, r, px, l.left, l.top);
    c.text(l.left, kGap + titleSize.height, title, kTitlePx, kInk, TextAnchor::Left);
    drawAxes(c, r, px, l);
    drawLegend(c, r, ids, l);
    return c;
}

} // namespace

std::uint32_t autoPixelScale(const field::MaterialRaster& raster, double verticalExaggeration) {
    const auto& g = raster.grid;
    if (g.nx == 0 || g.ny == 0 || !(g.dx > 0.0) || !(g.dy > 0.0))
        return 1;
    const double exaggeration =
        raster.plane == field::RasterPlane::Vertical ? verticalExaggeration : 1.0;
    // Sides of the raster part at one pixel per column.
    const double w1 = double(g.nx), h1 = double(g.ny) * (g.dy / g.dx) * exaggeration;
    if (!(h1 > 0.0) || !std::isfinite(h1))
        return 1;
    const double longer = std::max(w1, h1);
    if (longer >= kMinPngSidePx)
        return 1;
    // k * longer < kMinPngSidePx + longer < 2 * kMinPngSidePx: far below kMaxPngSidePx.
    return std::uint32_t(std::ceil(kMinPngSidePx / longer));
}

void writeMaterialPng(const field::MaterialRaster& raster, const std::filesystem::path& path,
                      const MaterialPngOptions& options) {
    const RasterPx px = rasterPixels(raster, options, path);
    auto draw = [&] {
        if (options.legend)
            return framedImage(raster, options, px);
        PngCanvas c(px.width, px.height);
        paintRaster(c, raster, px, 0, 0);
        return c;
    };
    const PngCanvas canvas = draw();
    AtomicFile out(path);
    canvas.writePng(out.tempPath(), path);
    out.commit();
}

} // namespace strata::io
