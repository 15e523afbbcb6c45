// readRaster() dispatch and sampling at world coordinates.

#include "strata/io/raster/Raster.hpp"

#include "strata/core/GridSampling.hpp"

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
    return sampling == RasterSampling::Nearest ? sampleNearest(raster.grid, raster.values, x, y)
                                               : sampleBilinear(raster.grid, raster.values, x, y);
}

} // namespace strata::io
