// Horizon surfaces (thesis table 4.2, subset): top, base and thickness of a material (or a
// union of materials) in every stack, as a scalar map in metres.

#include "strata/algebra/Subset.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace strata::algebra {

std::string surfaceKindName(SurfaceKind kind) {
    switch (kind) {
    case SurfaceKind::Top:
        return "top";
    case SurfaceKind::Base:
        return "base";
    case SurfaceKind::Thickness:
        return "thickness";
    }
    return "top";
}

namespace {

/// The value of one stack; NaN when no interval is selected.
double stackValue(const StackView& s, const std::vector<bool>& selected, SurfaceKind kind,
                  double zBase) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double top = nan, base = nan, thickness = 0.0;
    double below = 0.0;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double t = s.top[k];
        if (selected[s.material[k]]) {
            if (std::isnan(base))
                base = below;
            top = t;
            thickness += t - below;
        }
        below = t;
    }
    if (std::isnan(top))
        return nan;
    switch (kind) {
    case SurfaceKind::Top:
        return zBase + top;
    case SurfaceKind::Base:
        return zBase + base;
    case SurfaceKind::Thickness:
        return thickness;
    }
    return nan;
}

} // namespace

field::ScalarRaster surface(const StackGrid& grid, std::span<const MaterialId> materials,
                            SurfaceKind kind) {
    const MaterialTable& table = grid.materials();
    if (materials.empty())
        throw ValueError("surface: no material given; name the material whose " +
                         surfaceKindName(kind) + " to map");
    std::vector<bool> selected(table.size(), false);
    std::string name;
    for (MaterialId id : materials) {
        if (!table.contains(id))
            throw ValueError("surface: material id " + std::to_string(id) +
                             " is not in the model's table of " + std::to_string(table.size()) +
                             " materials; name a material of the model");
        if (selected[id])
            continue;
        selected[id] = true;
        name += (name.empty() ? "" : "+") + table.at(id).name;
    }
    field::ScalarRaster out;
    out.grid = grid.grid();
    out.name = name + " " + surfaceKindName(kind);
    out.unit = "m";
    const std::uint64_t cells = grid.cellCount();
    out.values.resize(cells);
    const long long n = static_cast<long long>(cells);
    const double zBase = grid.zBase();
#pragma omp parallel for schedule(static) if (cells > 16384)
    for (long long c = 0; c < n; ++c)
        out.values[std::size_t(c)] =
            stackValue(grid.stack(std::uint64_t(c)), selected, kind, zBase);
    return out;
}

field::ScalarRaster surface(const StackGrid& grid, const std::vector<std::string>& materials,
                            SurfaceKind kind) {
    std::vector<MaterialId> ids;
    for (const auto& m : materials)
        ids.push_back(resolveMaterial(grid.materials(), m));
    return surface(grid, ids, kind);
}

} // namespace strata::algebra
