#include "strata/model/LayerCake.hpp"

#include "LayerData.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace strata::model {

namespace {
using detail::PreparedData;
using detail::PreparedHole;

// Appends intervals bottom-up into the builder's sink, which keeps them canonical. A top at
// or below the one under it (after float rounding) is skipped, not an error: clipped horizons
// and hole logs that overlap the model below meet there.
struct StackOut {
    double zBase = 0.0;
    StackSink& sink;

    void push(MaterialId id, double topElevationM) {
        auto t = static_cast<float>(topElevationM - zBase);
        if (t > sink.currentTop())
            sink.push(id, t);
    }
};

// Everything the per-cell loop needs, built once.
struct Cake {
    const PreparedData* data = nullptr;
    std::optional<ScatterInterpolator> top;
    std::vector<std::optional<ScatterInterpolator>> unit; // units 0 .. cakeUnits - 2
    std::vector<HorizonMethod> method;                    // what unit[k] interpolates

    // Horizon elevations e_0 (surface) .. e_K (= z_base) at a point relative to the origin;
    // unit k spans (e_{k+1}, e_k]. `hole` overrides the values with the hole's own.
    void horizons(double x, double y, double surface, const PreparedHole* hole,
                  std::vector<double>& e) const {
        auto K = data->cakeUnits;
        e.assign(K + 1, data->zBase);
        double top0 = hole                     ? hole->hole->collarZ
                      : std::isfinite(surface) ? surface
                                               : top->predict(x, y);
        e[0] = std::max(top0, data->zBase);
        double depth = 0.0; // of the base of the unit above, metres below top0
        for (std::size_t k = 0; k + 1 < K; ++k) {
            double next = depth; // a unit no hole reaches has no thickness
            if (unit[k])
                next = detail::stepDown(method[k], depth, unit[k]->predict(x, y), top0);
            if (hole && hole->picks.isKnown(k))
                next = hole->picks.baseDepthM(k);
            else if (hole && std::int64_t(k) == hole->picks.deepestUnit)
                next = std::max(next, hole->picks.bottomDepthM);
            depth = next;
            e[k + 1] = std::max(data->zBase, top0 - depth);
        }
    }

    void cakeStack(const std::vector<double>& e, double clipM, StackOut& out) const {
        for (std::size_t k = data->cakeUnits; k-- > 0;)
            out.push(data->unitMaterial[k], std::min(e[k], clipM));
    }

    // A borehole's cell: the model below its last interval, its log (gaps unknown) above.
    void holeStack(const PreparedHole& p, double x, double y, StackOut& out) const {
        const auto& h = *p.hole;
        std::vector<double> e;
        horizons(x, y, NAN, &p, e);
        double current = h.collarZ - p.totalDepthM;
        cakeStack(e, current, out);
        std::vector<const field::LogInterval*> ivs;
        for (const auto& iv : h.intervals)
            if (iv.baseDepthM > iv.topDepthM)
                ivs.push_back(&iv);
        std::sort(ivs.begin(), ivs.end(),
                  [](auto* a, auto* b) { return a->topDepthM < b->topDepthM; });
        for (auto it = ivs.rbegin(); it != ivs.rend(); ++it) {
            const auto& iv = **it;
            if (h.collarZ - iv.baseDepthM > current)
                out.push(kUnknownMaterial, h.collarZ - iv.baseDepthM);
            auto m = iv.unit.empty() ? kUnknownMaterial : data->codeMaterial.at(iv.unit);
            out.push(m, h.collarZ - iv.topDepthM);
            current = h.collarZ - iv.topDepthM;
        }
    }
};

Cake makeCake(const PreparedData& d, const LayerCakeOptions& options,
              std::vector<VariableFit>& fits) {
    auto io = options.interpolator;
    detail::KindChoice choice{std::vector<InterpolatorKind>(d.cakeUnits, io.kind),
                              std::vector<HorizonMethod>(d.cakeUnits, options.method),
                              {}};
    if (io.kind == InterpolatorKind::Auto)
        choice = detail::chooseKinds(d, options);
    Cake cake;
    cake.data = &d;
    auto add = [&](detail::VariableData v, std::size_t var) {
        auto kind = choice.kinds[var];
        auto method = choice.methods[var];
        io.kind = kind;
        if (v.points.empty()) {
            fits.push_back({v.name, 0, false, std::nullopt, kind, method});
            return std::optional<ScatterInterpolator>();
        }
        ScatterInterpolator s(std::move(v.points), std::move(v.values), io);
        fits.push_back({v.name, s.size(), v.isLowerBound, s.variogram(), kind, method});
        return std::optional<ScatterInterpolator>(std::move(s));
    };
    cake.top = add(detail::topData(d), 0);
    for (std::size_t k = 0; k + 1 < d.cakeUnits; ++k) {
        cake.method.push_back(choice.methods[k + 1]);
        cake.unit.push_back(add(detail::horizonData(d, k, choice.methods[k + 1]), k + 1));
    }
    return cake;
}
} // namespace

std::string_view horizonMethodName(HorizonMethod method) {
    switch (method) {
    case HorizonMethod::Thickness:
        return "thickness";
    case HorizonMethod::Depth:
        return "depth";
    case HorizonMethod::Elevation:
        return "elevation";
    }
    return "?";
}

Grid2D gridForBoreholes(const field::BoreholeSet& set, double cellSizeM, double marginM) {
    if (set.holes.empty())
        throw ValueError("grid: the borehole set is empty (no borehole with a position and a "
                         "log was read)");
    if (!(cellSizeM > 0.0) || !std::isfinite(cellSizeM))
        throw ValueError("grid: cell size " + shortestDecimal(cellSizeM) + " m is not > 0");
    if (!(marginM >= 0.0) || !std::isfinite(marginM))
        throw ValueError("grid: margin " + shortestDecimal(marginM) + " m is not >= 0");
    double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
    for (const auto& h : set.holes) {
        if (!std::isfinite(h.x) || !std::isfinite(h.y))
            throw ValueError("grid: borehole " + h.id + " has a non-finite collar position");
        minX = std::min(minX, h.x), maxX = std::max(maxX, h.x);
        minY = std::min(minY, h.y), maxY = std::max(maxY, h.y);
    }
    Grid2D g;
    g.dx = g.dy = cellSizeM;
    g.srs = set.srs;
    // Snapping the origin to whole cells makes grids of one site line up across runs.
    g.x0 = std::floor((minX - marginM) / cellSizeM) * cellSizeM;
    g.y0 = std::floor((minY - marginM) / cellSizeM) * cellSizeM;
    double nx = std::max(1.0, std::ceil((maxX + marginM - g.x0) / cellSizeM));
    double ny = std::max(1.0, std::ceil((maxY + marginM - g.y0) / cellSizeM));
    if (nx * ny > 1e9)
        throw ValueError("grid: " + shortestDecimal(nx) + " x " + shortestDecimal(ny) +
                         " cells of " + shortestDecimal(cellSizeM) +
                         " m exceed 1e9 cells; choose a larger cell size");
    g.nx = static_cast<std::uint32_t>(nx);
    g.ny = static_cast<std::uint32_t>(ny);
    return g;
}

std::optional<std::string> gridSizeAdvice(const Grid2D& grid, std::size_t holes) {
    const double cells = double(grid.nx) * double(grid.ny);
    if (cells <= 1e6 || cells <= 1e4 * double(std::max<std::size_t>(holes, 1)))
        return std::nullopt;
    const double area = double(grid.nx) * grid.dx * double(grid.ny) * grid.dy;
    const double wanted = std::sqrt(area / 250000.0);
    // The next step of 1, 2, 5 x 10^k at or above the size that gives 250 000 cells.
    const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
    double cell = decade * 10.0;
    for (double m : {1.0, 2.0, 5.0})
        if (decade * m >= wanted) {
            cell = decade * m;
            break;
        }
    return "the grid has " + shortestDecimal(cells) + " cells (" + std::to_string(grid.nx) + " x " +
           std::to_string(grid.ny) + " of " + shortestDecimal(grid.dx) + " m) for " +
           std::to_string(holes) + " borehole(s); that costs time and memory the holes cannot "
           "justify: consider --cell " + shortestDecimal(cell) + " (about " +
           shortestDecimal(std::round(area / (cell * cell))) + " cells)";
}

LayerCakeResult buildLayerCake(const field::BoreholeSet& set, const LayerCakeOptions& options) {
    auto d = detail::prepare(set, options);
    LayerCakeResult result;
    auto cake = makeCake(d, options, result.fits);
    const auto& g = d.grid;
    auto ncells = g.cellCount();
    std::vector<double> surface(ncells, NAN);
    if (options.topSurface) // serially: the callback need not be thread-safe
        for (std::uint64_t c = 0; c < ncells; ++c) {
            auto ij = g.cellIndex(c);
            surface[c] = options.topSurface(g.centreX(ij.i), g.centreY(ij.j));
        }
    std::vector<std::int64_t> holeOf(ncells, -1);
    for (std::size_t k = 0; k < d.holes.size(); ++k)
        if (d.holes[k].cell)
            holeOf[*d.holes[k].cell] = std::int64_t(k);

    StackBuildSpec spec;
    spec.grid = g;
    spec.zBase = d.zBase;
    spec.materials = d.materials;
    spec.cellFlags = true;
    // Small grids run serially: on a loaded machine waking threads costs milliseconds.
    if (ncells * d.cakeUnits < 16384)
        spec.threads = 1;
    result.grid = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        thread_local std::vector<double> e;
        StackOut out{d.zBase, sink};
        auto ij = g.cellIndex(c);
        const double x = (ij.i + 0.5) * g.dx, y = (ij.j + 0.5) * g.dy;
        if (holeOf[c] >= 0) {
            cake.holeStack(d.holes[std::size_t(holeOf[c])], x, y, out);
            sink.setFlags(kCellFlagBorehole);
            return;
        }
        cake.horizons(x, y, surface[c], nullptr, e);
        cake.cakeStack(e, INFINITY, out);
    });
    result.column = d.column;
    result.warnings = std::move(d.warnings);
    for (const auto& p : d.holes)
        result.boreholesUsed.push_back(p.hole->id);
    return result;
}

} // namespace strata::model
