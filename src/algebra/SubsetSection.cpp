// Vertical cross section along a polyline (thesis table 4.2, subset): one column per step
// along the path, filled from the intervals of the stack under the column's centre.

#include "strata/algebra/Subset.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace strata::algebra {

namespace {

/// Cumulative distance at each vertex, after checking the path.
std::vector<double> vertexDistances(std::span<const field::MapPoint> path) {
    if (path.size() < 2)
        throw ValueError("section: the path has " + std::to_string(path.size()) +
                         " point(s); give at least 2 map points (x y) to cut along");
    std::vector<double> d(path.size(), 0.0);
    for (std::size_t k = 0; k < path.size(); ++k) {
        if (!std::isfinite(path[k].x) || !std::isfinite(path[k].y))
            throw ValueError("section: path point " + std::to_string(k + 1) + " (" +
                             shortestDecimal(path[k].x) + ", " + shortestDecimal(path[k].y) +
                             ") is not finite; give finite map coordinates");
        if (k)
            d[k] = d[k - 1] + std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
    }
    if (!(d.back() > 0.0))
        throw ValueError("section: all path points coincide, so the section has no length; "
                         "give at least two distinct map points");
    return d;
}

/// The map point at distance `s` along the path (clamped to its ends).
field::MapPoint pointAt(std::span<const field::MapPoint> path, const std::vector<double>& d,
                        double s) {
    auto it = std::upper_bound(d.begin(), d.end(), s);
    std::size_t k = it == d.begin() ? 0 : std::size_t(it - d.begin()) - 1;
    if (k + 1 >= path.size())
        return path.back();
    const double len = d[k + 1] - d[k];
    const double t = len > 0.0 ? (s - d[k]) / len : 0.0;
    return {path[k].x + t * (path[k + 1].x - path[k].x),
            path[k].y + t * (path[k + 1].y - path[k].y)};
}

/// Row height when none is given: the thinnest interval in the columns, so every interval
/// shows, clamped so the section has 64 to 4096 rows (hair-thin intervals would otherwise ask
/// for millions of rows, coarse models for a handful).
double autoDz(const StackGrid& grid, const std::vector<std::optional<std::uint64_t>>& cells,
              double rangeM) {
    double finest = std::numeric_limits<double>::infinity();
    for (const auto& c : cells) {
        if (!c)
            continue;
        auto s = grid.stack(*c);
        double below = 0.0;
        for (std::size_t k = 0; k < s.size(); ++k) {
            finest = std::min(finest, double(s.top[k]) - below);
            below = s.top[k];
        }
    }
    return std::clamp(finest, rangeM / 4096.0, rangeM / 64.0);
}

/// Fill one column of `out` (rows r = 0..ny-1 at heights (r + 1/2) dz above zBase).
void fillColumn(const StackView& s, double dz, std::uint32_t ny, std::uint32_t nx,
                std::uint32_t column, std::vector<MaterialId>& out) {
    std::uint32_t r = 0;
    for (std::size_t k = 0; k < s.size() && r < ny; ++k) {
        const double top = s.top[k];
        // Same comparison as StackView::materialAt: row centre h belongs to k while h <= top.
        for (; r < ny && (double(r) + 0.5) * dz <= top; ++r)
            out[column + std::size_t(nx) * r] = s.material[k];
    }
}

} // namespace

field::MaterialRaster section(const StackGrid& grid, std::span<const field::MapPoint> path,
                              const SectionOptions& options) {
    const auto d = vertexDistances(path);
    const double length = d.back();
    const Grid2D& g = grid.grid();
    const double step = options.stepM != 0.0 ? options.stepM : std::min(g.dx, g.dy) / 2.0;
    if (!(step > 0.0) || !std::isfinite(step) || !(options.dzM >= 0.0) ||
        !std::isfinite(options.dzM))
        throw ValueError("section: step " + shortestDecimal(options.stepM) + " and dz " +
                         shortestDecimal(options.dzM) +
                         " must be finite and >= 0 (0 chooses them); give positive values");
    const double columnsWanted = std::max(1.0, std::ceil(length / step));
    if (columnsWanted > double(kMaxSectionPixels))
        throw ValueError("section: a step of " + shortestDecimal(step) + " along a path of " +
                         shortestDecimal(length) + " makes too many columns; give a larger step");
    const auto nx = std::uint32_t(columnsWanted);
    const double dx = length / nx;

    std::vector<std::optional<std::uint64_t>> cells(nx);
    float highest = 0.0f;
    for (std::uint32_t c = 0; c < nx; ++c) {
        auto p = pointAt(path, d, (c + 0.5) * dx);
        if (auto cell = g.cellAt(p.x, p.y)) {
            cells[c] = g.cellNumber(*cell);
            auto s = grid.stack(*cells[c]);
            if (s.size())
                highest = std::max(highest, s.top[s.size() - 1]);
        }
    }
    // A path over nothing but empty stacks still gets one row, of unknown.
    const double range = highest > 0.0f ? double(highest) : 1.0;
    const double dz = options.dzM > 0.0 ? options.dzM
                      : highest > 0.0f  ? autoDz(grid, cells, range)
                                        : range;
    // The tolerance keeps range / (range / 4096) from rounding up to 4097 rows.
    const double rows = std::max(1.0, std::ceil(range / dz * (1.0 - 1e-12)));
    if (rows * nx > double(kMaxSectionPixels))
        throw ValueError("section: " + shortestDecimal(double(nx)) + " columns by " +
                         shortestDecimal(rows) + " rows (dz " + shortestDecimal(dz) +
                         " m) is more than the " + std::to_string(kMaxSectionPixels) +
                         " pixels a section may have; give a larger step or dz");
    const auto ny = std::uint32_t(rows);

    field::MaterialRaster out;
    out.plane = field::RasterPlane::Vertical;
    out.grid = Grid2D{0.0, grid.zBase(), dx, dz, nx, ny, g.srs};
    out.materials = grid.materials();
    out.path.assign(path.begin(), path.end());
    out.values.assign(std::size_t(nx) * ny, kUnknownMaterial);
    const long long n = nx;
#pragma omp parallel for schedule(static) if (std::uint64_t(nx) * ny > 65536)
    for (long long c = 0; c < n; ++c)
        if (cells[std::size_t(c)])
            fillColumn(grid.stack(*cells[std::size_t(c)]), dz, ny, nx, std::uint32_t(c),
                       out.values);
    return out;
}

} // namespace strata::algebra
