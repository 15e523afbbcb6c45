// readRaster() dispatch and sampling at world coordinates.

#include "strata/io/raster/Raster.hpp"

#include "io/raster/RasterDetail.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace strata::io {

namespace {

bool hasAscExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (auto& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".asc";
}

} // namespace

RasterGrid readRaster(const std::filesystem::path& path, const RasterReadOptions& options) {
    const bool ascii = options.format == RasterFormat::AsciiGrid ||
                       (options.format == RasterFormat::Auto && hasAscExtension(path));
    if (ascii) {
        if (!options.variable.empty() || options.band != 1)
            throw ValueError(path.string() + ": an ASCII grid has one band and no variables");
        return readAsciiGrid(path, options);
    }
    return detail::readGdalRaster(path, options);
}

double sampleRaster(const RasterGrid& raster, double x, double y, RasterSampling sampling) {
    const Grid2D& g = raster.grid;
    auto cell = g.cellAt(x, y);
    if (!cell)
        return std::nan("");
    const double here = raster.at(cell->i, cell->j);
    if (sampling == RasterSampling::Nearest || std::isnan(here))
        return here;
    // Fractional position between cell centres, clamped to the outermost centres.
    const double fx = std::clamp((x - g.x0) / g.dx - 0.5, 0.0, double(g.nx - 1));
    const double fy = std::clamp((y - g.y0) / g.dy - 0.5, 0.0, double(g.ny - 1));
    const auto i0 = std::uint32_t(fx), j0 = std::uint32_t(fy);
    const std::uint32_t i1 = std::min(i0 + 1, g.nx - 1), j1 = std::min(j0 + 1, g.ny - 1);
    const double tx = fx - i0, ty = fy - j0;
    const double w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    const double v[4] = {raster.at(i0, j0), raster.at(i1, j0), raster.at(i0, j1),
                         raster.at(i1, j1)};
    double sum = 0, weight = 0;
    for (int k = 0; k < 4; ++k)
        if (!std::isnan(v[k]) && w[k] > 0)
            sum += w[k] * v[k], weight += w[k];
    return weight > 0 ? sum / weight : here;
}

} // namespace strata::io
