#include "strata/algebra/GeometricTransform.hpp"

#include "StackRemap_detail.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace strata::algebra {

namespace detail {

StackGrid remapStacks(const StackGrid& in, const Grid2D& outGrid, double zBaseM,
                      const SourceCellFn& source, unsigned threads) {
    StackBuildSpec spec;
    spec.grid = outGrid;
    spec.zBase = zBaseM;
    spec.materials = in.materials();
    for (const auto& p : in.properties())
        spec.properties.push_back({p.name, p.unit});
    const auto flags = in.cellFlags();
    spec.cellFlags = !flags.empty();
    spec.threads = threads;
    const auto& props = in.properties();
    auto out = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        const auto src = source(cell);
        if (!src)
            return;
        thread_local std::vector<float> values;
        values.resize(props.size());
        const auto s = in.stack(*src);
        const auto base = in.offsets()[*src];
        for (std::size_t k = 0; k < s.size(); ++k) {
            for (std::size_t q = 0; q < props.size(); ++q)
                values[q] = props[q].values[base + k];
            sink.push(s.material[k], s.top[k], values);
        }
        if (!flags.empty())
            sink.setFlags(flags[*src]);
    });
    out.setVoxelSource(in.voxelSource()); // the vertical axis is untouched
    return out;
}

} // namespace detail

namespace {

void requireFinite(double v, const char* what) {
    if (!std::isfinite(v))
        throw ValueError(std::string("translation: ") + what + " = " + shortestDecimal(v) +
                         " is not a finite number; give the shift as a number");
}

} // namespace

StackGrid translate(const StackGrid& grid, double dxSrs, double dySrs, double dzM,
                    unsigned threads) {
    requireFinite(dxSrs, "dx (SRS units)");
    requireFinite(dySrs, "dy (SRS units)");
    requireFinite(dzM, "dz (metres)");
    Grid2D g = grid.grid();
    g.x0 += dxSrs;
    g.y0 += dySrs;
    return detail::remapStacks(
        grid, g, grid.zBase() + dzM, [](std::uint64_t c) { return std::optional{c}; }, threads);
}

StackGrid rotate90(const StackGrid& grid, int quarterTurns, RotationPivot pivot, unsigned threads) {
    const Grid2D& in = grid.grid();
    const int q = ((quarterTurns % 4) + 4) % 4;
    const double w = double(in.nx) * in.dx, h = double(in.ny) * in.dy;
    const double px = pivot == RotationPivot::GridCentre ? in.x0 + w / 2 : 0.0;
    const double py = pivot == RotationPivot::GridCentre ? in.y0 + h / 2 : 0.0;
    Grid2D out = in;
    if (q == 1 || q == 3) {
        std::swap(out.nx, out.ny);
        std::swap(out.dx, out.dy);
    }
    // The output origin is the image of the corner of the input extent that becomes the
    // south-west corner: (x0, y0 + h) at +90, (x0 + w, y0 + h) at 180, (x0 + w, y0) at -90.
    if (q == 1) {
        out.x0 = px - (in.y0 + h - py);
        out.y0 = py + (in.x0 - px);
    } else if (q == 2) {
        out.x0 = px - (in.x0 + w - px);
        out.y0 = py - (in.y0 + h - py);
    } else if (q == 3) {
        out.x0 = px + (in.y0 - py);
        out.y0 = py - (in.x0 + w - px);
    }
    const std::uint64_t nx = in.nx, ny = in.ny;
    const std::uint32_t onx = out.nx;
    return detail::remapStacks(
        grid, out, grid.zBase(),
        [q, nx, ny, onx](std::uint64_t c) -> std::optional<std::uint64_t> {
            const std::uint64_t i = c % onx, j = c / onx;
            switch (q) {
            case 1:
                return j + nx * (ny - 1 - i);
            case 2:
                return (nx - 1 - i) + nx * (ny - 1 - j);
            case 3:
                return (nx - 1 - j) + nx * i;
            default:
                return c;
            }
        },
        threads);
}

StackGrid mirror(const StackGrid& grid, MirrorAxis axis, unsigned threads) {
    const std::uint64_t nx = grid.grid().nx, ny = grid.grid().ny;
    return detail::remapStacks(
        grid, grid.grid(), grid.zBase(),
        [axis, nx, ny](std::uint64_t c) -> std::optional<std::uint64_t> {
            const std::uint64_t i = c % nx, j = c / nx;
            return axis == MirrorAxis::X ? (nx - 1 - i) + nx * j : i + nx * (ny - 1 - j);
        },
        threads);
}

} // namespace strata::algebra
