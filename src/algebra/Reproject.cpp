#include "strata/algebra/GeometricTransform.hpp"

#include "StackRemap_detail.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace strata::algebra {

namespace {

/// Whether a CRS lists its northing (or latitude) first, so grid (x, y) must be swapped.
bool isNorthingFirst(const srs::Srs& s) {
    const auto axes = s.axes();
    return !axes.empty() &&
           (axes.front().abbreviation == "Lat" || axes.front().abbreviation == "N");
}

/// Converts grid-plane points (x = easting or longitude, y = northing or latitude) between two
/// CRSs, applying each side's axis order once.
class PlaneTransform {
  public:
    PlaneTransform(const srs::Srs& from, const srs::Srs& to)
        : m_t(from, to), m_swapIn(isNorthingFirst(from)), m_swapOut(isNorthingFirst(to)) {}
    /// The point in the target plane; throws ValueError outside the conversion's domain.
    std::pair<double, double> apply(double x, double y) const {
        const auto out = m_t.apply(m_swapIn ? srs::Coord3{y, x, 0.0} : srs::Coord3{x, y, 0.0});
        return m_swapOut ? std::pair{out.y, out.x} : std::pair{out.x, out.y};
    }

  private:
    srs::Transform m_t;
    bool m_swapIn, m_swapOut;
};

srs::Srs modelSrs(const Grid2D& g) {
    if (g.srs.empty())
        throw ValueError("SRS conversion: the model has no SRS, so there is nothing to convert "
                         "from; give the model its SRS first");
    return srs::Srs::parse(g.srs);
}

void requireConvertible(const srs::Srs& s, const char* role) {
    if (!s.isConvertible())
        throw UnsupportedError(std::string("SRS conversion: the ") + role + " SRS " + s.shortId() +
                               " (" + s.name() + ") is not one Strata converts; " +
                               "it converts between " + srs::convertibleSrsList());
    if (s.kind() == srs::SrsKind::Geocentric)
        throw UnsupportedError(std::string("SRS conversion: the ") + role + " SRS " + s.shortId() +
                               " is geocentric: stacks need a horizontal grid "
                               "and a vertical axis; convert to a geographic, UTM, UPS or "
                               "local ENU SRS instead");
}

/// The model's outline in the target plane: every cell corner along the boundary (at least
/// 16 points a side), counterclockwise.
std::vector<std::pair<double, double>> outline(const Grid2D& g, const PlaneTransform& t) {
    const std::uint32_t sx = std::max<std::uint32_t>(16, g.nx),
                        sy = std::max<std::uint32_t>(16, g.ny);
    const double w = double(g.nx) * g.dx, h = double(g.ny) * g.dy;
    std::vector<std::pair<double, double>> src;
    for (std::uint32_t k = 0; k < sx; ++k)
        src.emplace_back(g.x0 + w * k / sx, g.y0);
    for (std::uint32_t k = 0; k < sy; ++k)
        src.emplace_back(g.x0 + w, g.y0 + h * k / sy);
    for (std::uint32_t k = 0; k < sx; ++k)
        src.emplace_back(g.x0 + w - w * k / sx, g.y0 + h);
    for (std::uint32_t k = 0; k < sy; ++k)
        src.emplace_back(g.x0, g.y0 + h - h * k / sy);
    std::vector<std::pair<double, double>> out;
    out.reserve(src.size());
    for (const auto& [x, y] : src) {
        try {
            out.push_back(t.apply(x, y));
        } catch (const ValueError& e) {
            throw ValueError("SRS conversion: the model's outline point (" + shortestDecimal(x) +
                             ", " + shortestDecimal(y) + ") cannot be converted (" + e.what() +
                             "); the model lies outside the target SRS's domain: choose a "
                             "target that covers it (e.g. the UTM zone of its centre)");
        }
        if (!std::isfinite(out.back().first) || !std::isfinite(out.back().second))
            throw ValueError("SRS conversion: the model's outline point (" + shortestDecimal(x) +
                             ", " + shortestDecimal(y) +
                             ") has no finite coordinates in the "
                             "target SRS; choose a target that covers the model");
    }
    return out;
}

/// Area of a polygon by the shoelace formula, target units squared.
double polygonArea(const std::vector<std::pair<double, double>>& p) {
    double twice = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const auto& [x0, y0] = p[k];
        const auto& [x1, y1] = p[(k + 1) % p.size()];
        twice += x0 * y1 - x1 * y0;
    }
    return std::abs(twice) / 2;
}

std::uint32_t cellsAcross(double extent, double cell, const char* axis) {
    const double n = std::max(1.0, std::ceil(extent / cell - 1e-9));
    if (n > double(std::numeric_limits<std::uint32_t>::max()))
        throw ValueError(std::string("SRS conversion: a cell size of ") + shortestDecimal(cell) +
                         " target units gives " + shortestDecimal(n) + " cells along " + axis +
                         "; give a larger cell size");
    return std::uint32_t(n);
}

} // namespace

StackGrid reproject(const StackGrid& grid, const srs::Srs& target, const ReprojectSpec& spec) {
    if (spec.cellSize && !(*spec.cellSize > 0.0 && std::isfinite(*spec.cellSize)))
        throw ValueError("SRS conversion: cell size " + shortestDecimal(*spec.cellSize) +
                         " target units is not > 0; give a positive cell size");
    const Grid2D& in = grid.grid();
    const auto from = modelSrs(in);
    if (from == target && !spec.cellSize)
        return grid;
    if (!(from == target)) {
        requireConvertible(from, "model's");
        requireConvertible(target, "target");
    }
    const PlaneTransform forward(from, target);
    const auto ring = outline(in, forward);
    double minX = ring[0].first, maxX = minX, minY = ring[0].second, maxY = minY;
    for (const auto& [x, y] : ring) {
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
    }
    const double cell =
        spec.cellSize ? *spec.cellSize : std::sqrt(polygonArea(ring) / double(in.cellCount()));
    if (!(cell > 0.0))
        throw ValueError("SRS conversion: the model's outline has no area in " + target.shortId() +
                         "; give a cell size");
    Grid2D out;
    out.x0 = minX;
    out.y0 = minY;
    out.dx = out.dy = cell;
    out.nx = cellsAcross(maxX - minX, cell, "x");
    out.ny = cellsAcross(maxY - minY, cell, "y");
    out.srs = target.shortId();
    if (out.cellCount() > std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
        throw ValueError("SRS conversion: a cell size of " + shortestDecimal(cell) +
                         " target units gives " + std::to_string(out.nx) + " x " +
                         std::to_string(out.ny) +
                         " cells, more than 2^32; give a larger "
                         "cell size");
    const PlaneTransform back(target, from);
    return detail::remapStacks(
        grid, out, grid.zBase(),
        [&](std::uint64_t c) -> std::optional<std::uint64_t> {
            const auto ij = out.cellIndex(c);
            std::pair<double, double> p;
            try {
                p = back.apply(out.centreX(ij.i), out.centreY(ij.j));
            } catch (const ValueError&) {
                return std::nullopt; // outside the conversion's domain: no source stack
            }
            const auto src = in.cellAt(p.first, p.second);
            if (!src)
                return std::nullopt;
            return in.cellNumber(*src);
        },
        spec.threads);
}

} // namespace strata::algebra
