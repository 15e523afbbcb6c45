#include "strata/render/DrapeFile.hpp"

#include "strata/io/image/ImageRead.hpp"
#include "strata/io/raster/Raster.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strata::render {

namespace {
DrapeFile readPlainImage(const std::filesystem::path& path, const std::array<double, 4>& e) {
    if (!(e[2] > e[0] && e[3] > e[1]) || !std::isfinite(e[0] + e[1] + e[2] + e[3]))
        throw ValueError(path.string() + ": the drape extent must be XMIN,YMIN,XMAX,YMAX with "
                                         "XMAX > XMIN and YMAX > YMIN");
    const auto px = io::readImageRgba(path);
    DrapeFile f;
    auto& g = f.image.grid;
    g.x0 = e[0];
    g.y0 = e[1];
    g.nx = px.width;
    g.ny = px.height;
    g.dx = (e[2] - e[0]) / px.width;
    g.dy = (e[3] - e[1]) / px.height;
    // Images are stored top row first; the drape's row 0 is the south one.
    f.image.rgba.resize(px.rgba.size());
    const std::size_t row = 4 * std::size_t(px.width);
    for (std::uint32_t j = 0; j < px.height; ++j)
        std::copy_n(&px.rgba[row * (px.height - 1 - j)], row, &f.image.rgba[row * j]);
    return f;
}

DrapeFile readRasterBands(const std::filesystem::path& path, const std::vector<int>& bands) {
    if (!bands.empty() && bands.size() != 1 && bands.size() != 3)
        throw ValueError(path.string() + ": give one band (grey) or three (red, green, blue)");
    const auto band = [&](int b) {
        io::RasterReadOptions o;
        o.band = b;
        return io::readRaster(path, o);
    };
    std::vector<io::RasterGrid> rasters;
    if (!bands.empty()) {
        for (int b : bands) rasters.push_back(band(b));
    } else {
        // Bands 1, 2, 3 as red, green, blue; a file of fewer bands reads as grey.
        rasters.push_back(band(1));
        try {
            auto g = band(2);
            auto b = band(3);
            rasters.push_back(std::move(g));
            rasters.push_back(std::move(b));
        } catch (const ValueError&) {
        }
    }
    DrapeFile f;
    f.image.grid = rasters[0].grid;
    f.srs = rasters[0].grid.srs;
    const std::size_t n = f.image.grid.cellCount();
    f.image.rgba.assign(4 * n, 255);
    for (std::size_t c = 0; c < 3; ++c) {
        const auto& r = rasters[std::min(c, rasters.size() - 1)];
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double v : r.values)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
        const bool bytes = lo >= 0.0 && hi <= 255.0;
        const double scale = bytes ? 1.0 : (hi > lo ? 255.0 / (hi - lo) : 0.0);
        const double offset = bytes ? 0.0 : lo;
        for (std::size_t p = 0; p < n; ++p) {
            const double v = r.values[p];
            if (!std::isfinite(v)) {
                f.image.rgba[4 * p + 3] = 0;
                continue;
            }
            f.image.rgba[4 * p + c] = std::uint8_t(std::lround(std::clamp((v - offset) * scale, 0.0, 255.0)));
        }
    }
    return f;
}
} // namespace

DrapeFile readDrapeFile(const std::filesystem::path& path, const DrapeReadOptions& options) {
    if (options.extent) return readPlainImage(path, *options.extent);
    return readRasterBands(path, options.bands);
}

} // namespace strata::render
