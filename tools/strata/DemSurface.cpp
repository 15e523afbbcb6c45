#include "DemSurface.hpp"

#include "CrashGuard.hpp"

#include "strata/io/raster/Raster.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>

namespace strata::cli {

namespace {
bool latitudeFirst(const srs::Srs& s) {
    const auto axes = s.axes();
    return !axes.empty() && axes.front().abbreviation == "Lat";
}
} // namespace

DemSurface readDemSurface(const std::string& path, const std::string& setSrs, const Streams& s) {
    auto raster = [&] {
        ReadCrashGuard guard(path); // GDAL decodes the file
        return io::readRaster(path);
    }();
    const std::string demSrs = raster.grid.srs;
    DemSurface dem;
    dem.description = path + " (" + (demSrs.empty() ? std::string("no SRS") : demSrs) + ")";
    auto heights = model::surfaceFromGrid({raster.grid, raster.values});
    if (demSrs.empty() || setSrs.empty()) {
        if (demSrs != setSrs)
            s.err << "strata convert: warning: --dem " << path << ": "
                  << (demSrs.empty() ? "the DEM has no SRS; taken to be the boreholes' (" +
                                           setSrs + ")"
                                     : "the boreholes have no SRS; taken to be the DEM's (" +
                                           demSrs + ")")
                  << "\n";
        dem.height = std::move(heights);
        return dem;
    }
    const auto from = srs::Srs::parse(setSrs);
    const auto to = srs::Srs::parse(demSrs);
    if (from == to) {
        dem.height = std::move(heights);
        return dem;
    }
    if (!from.isConvertible() || !to.isConvertible())
        throw ValueError("--dem " + path + ": the DEM is in " + to.shortId() + " (" + to.name() +
                         "), the boreholes in " + from.shortId() + " (" + from.name() +
                         "); Strata converts only between " + srs::convertibleSrsList() +
                         ": reproject the DEM to " + from.shortId() + " first (e.g. gdalwarp "
                         "-t_srs " + from.shortId() + ")");
    auto t = std::make_shared<srs::Transform>(from, to);
    const bool fromLatFirst = latitudeFirst(from), toLatFirst = latitudeFirst(to);
    // Points are (easting, northing) or (longitude, latitude) on both sides, as the readers
    // store them; the transform takes and gives each CRS's own axis order.
    dem.height = [t, heights, fromLatFirst, toLatFirst](double x, double y) {
        const srs::Coord3 in = fromLatFirst ? srs::Coord3{y, x, 0.0} : srs::Coord3{x, y, 0.0};
        srs::Coord3 out;
        try {
            out = t->apply(in);
        } catch (const Error&) {
            return double(NAN); // outside the target's domain (e.g. far from a UTM zone)
        }
        return toLatFirst ? heights(out.y, out.x) : heights(out.x, out.y);
    };
    s.err << "strata convert: --dem " << path << " is in " << to.shortId()
          << "; sampled through the srs layer from the boreholes' " << from.shortId() << "\n";
    return dem;
}

void checkDemCoverage(const DemSurface& dem, const Grid2D& grid, const Streams& s) {
    std::uint64_t covered = 0;
    const std::uint64_t cells = grid.cellCount();
    for (std::uint64_t c = 0; c < cells; ++c) {
        const auto ij = grid.cellIndex(c);
        if (std::isfinite(dem.height(grid.centreX(ij.i), grid.centreY(ij.j))))
            ++covered;
    }
    if (covered == 0)
        throw ValueError("--dem " + dem.description + " covers none of the model's " +
                         std::to_string(cells) + " cells (x " + shortestDecimal(grid.x0) + " to " +
                         shortestDecimal(grid.x0 + grid.nx * grid.dx) + ", y " +
                         shortestDecimal(grid.y0) + " to " +
                         shortestDecimal(grid.y0 + grid.ny * grid.dy) +
                         "): is it the right file, or in another SRS?");
    const double share = 100.0 * double(covered) / double(cells);
    char pct[32];
    std::snprintf(pct, sizeof pct, "%.1f", covered == cells ? 100.0 : std::min(share, 99.9));
    if (covered == cells) {
        s.err << "strata convert: --dem " << dem.description << " covers 100 % of the model's "
              << cells << " cells\n";
        return;
    }
    s.err << "strata convert: warning: --dem " << dem.description << " covers " << pct
          << " % of the model's " << cells << " cells (" << covered
          << "); the others take the ground level interpolated from the collars\n";
}

} // namespace strata::cli
