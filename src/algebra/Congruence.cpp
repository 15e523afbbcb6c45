// Congruence of two grids, and align / mergeMaterials / remapMaterials / rebase, each built
// with core's parallel stack builder.

#include "strata/algebra/Congruence.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/srs/Srs.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace strata::algebra {

namespace {
std::string num(double v) { return shortestDecimal(v); }

bool closeRel(double a, double b, double cell) {
    return std::abs(a - b) <= kGridToleranceRel * std::abs(cell);
}

// The nearest integer to `v` if `v` is one within the tolerance (in cells), else nothing.
std::optional<std::int64_t> wholeNumber(double v) {
    if (!std::isfinite(v))
        return std::nullopt;
    const double r = std::round(v);
    if (std::abs(v - r) > kGridToleranceRel || std::abs(r) > 9.0e15)
        return std::nullopt;
    return std::int64_t(r);
}

// N if `coarse` is N >= 2 times `fine` along both axes, else nothing.
std::optional<std::int64_t> cellFactor(const Grid2D& fine, const Grid2D& coarse) {
    auto fx = wholeNumber(coarse.dx / fine.dx), fy = wholeNumber(coarse.dy / fine.dy);
    if (!fx || !fy || *fx != *fy || *fx < 2)
        return std::nullopt;
    return fx;
}

std::string fraction(double cells) { return num(cells - std::round(cells)); }

// The sink's per-interval property values of interval k of `grid`, reused per thread.
std::span<const float> propertiesOf(const StackGrid& grid, std::uint64_t k) {
    thread_local std::vector<float> values;
    const auto& props = grid.properties();
    values.resize(props.size());
    for (std::size_t p = 0; p < props.size(); ++p)
        values[p] = props[p].values[k];
    return values;
}

StackBuildSpec specLike(const StackGrid& grid, Grid2D target, double zBase,
                        MaterialTable materials) {
    StackBuildSpec spec;
    spec.grid = std::move(target);
    spec.zBase = zBase;
    spec.materials = std::move(materials);
    for (const auto& p : grid.properties())
        spec.properties.push_back({p.name, p.unit});
    spec.cellFlags = !grid.cellFlags().empty();
    return spec;
}
} // namespace

bool sameSrs(std::string_view a, std::string_view b) {
    if (a.empty() || b.empty() || a == b)
        return true;
    try {
        return srs::Srs::parse(a) == srs::Srs::parse(b);
    } catch (const Error&) {
        return false; // one of them is not an identifier the srs layer reads, and they differ
    }
}

GridDifference compareGrids(const Grid2D& a, const Grid2D& b) {
    GridDifference d;
    const double cell = std::min(std::min(a.dx, a.dy), std::min(b.dx, b.dy));
    if (!closeRel(a.x0, b.x0, cell) || !closeRel(a.y0, b.y0, cell)) {
        d.origin = true;
        d.details.push_back("origin (" + num(a.x0) + ", " + num(a.y0) + ") against (" + num(b.x0) +
                            ", " + num(b.y0) + ")");
    }
    if (!closeRel(a.dx, b.dx, cell) || !closeRel(a.dy, b.dy, cell)) {
        d.cellSize = true;
        d.details.push_back("cell size " + num(a.dx) + " x " + num(a.dy) + " against " + num(b.dx) +
                            " x " + num(b.dy));
    }
    if (a.nx != b.nx || a.ny != b.ny) {
        d.counts = true;
        d.details.push_back(std::to_string(a.nx) + " x " + std::to_string(a.ny) +
                            " cells against " + std::to_string(b.nx) + " x " +
                            std::to_string(b.ny));
    }
    if (!sameSrs(a.srs, b.srs)) {
        d.srs = true;
        d.details.push_back("SRS " + a.srs + " against " + b.srs);
    }
    return d;
}

void requireCongruent(const Grid2D& a, const Grid2D& b, std::string_view nameA,
                      std::string_view nameB) {
    const auto d = compareGrids(a, b);
    if (d.congruent())
        return;
    const std::string A(nameA), B(nameB);
    std::string text = A + " and " + B + " are not on the same grid: ";
    for (std::size_t k = 0; k < d.details.size(); ++k)
        text += (k ? "; " : "") + d.details[k];
    const std::string alignCall = "align(" + B + ", " + A + ")";
    if (d.srs) {
        text += ". Convert one of them to the other's SRS first";
    } else if (d.cellSize) {
        const auto coarserB = cellFactor(a, b), coarserA = cellFactor(b, a);
        if (coarserB || coarserA) {
            const auto& fine = coarserB ? A : B;
            const auto& coarse = coarserB ? B : A;
            text += ". generalize(" + fine +
                    ", factor = " + std::to_string(coarserB ? *coarserB : *coarserA) + ") gives " +
                    fine + " the cells of " + coarse;
            if (d.origin || d.counts)
                text += "; then " + alignCall + " if the extents still differ";
        } else {
            text += ". Neither cell size is a whole multiple of the other, so no generalize "
                    "factor makes them match; resample one model onto the other's grid";
        }
    } else {
        const double ox = (b.x0 - a.x0) / a.dx, oy = (b.y0 - a.y0) / a.dy;
        if (wholeNumber(ox) && wholeNumber(oy))
            text += ". " + alignCall + " re-indexes " + B + " onto the grid of " + A +
                    " (cropping, and padding with empty stacks)";
        else
            text += ". The origins are " + fraction(ox) + " x " + fraction(oy) +
                    " cells off whole cells, so align cannot match them; resample one model "
                    "onto the other's grid";
    }
    throw ValueError(text);
}

void requireCongruent(const StackGrid& a, const StackGrid& b, std::string_view nameA,
                      std::string_view nameB) {
    requireCongruent(a.grid(), b.grid(), nameA, nameB);
}

StackGrid align(const StackGrid& grid, const Grid2D& target) {
    const auto& g = grid.grid();
    target.validate();
    const auto d = compareGrids(g, target);
    if (d.cellSize || d.srs) {
        std::string what;
        for (const auto& detail : d.details)
            if (detail.starts_with("cell size") || detail.starts_with("SRS"))
                what += (what.empty() ? "" : "; ") + detail;
        throw ValueError("align: the model and the target grid differ in " + what +
                         "; align moves a model by whole cells on the same cell size and SRS "
                         "(use generalize for another cell size)");
    }
    const double fx = (target.x0 - g.x0) / g.dx, fy = (target.y0 - g.y0) / g.dy;
    const auto ox = wholeNumber(fx), oy = wholeNumber(fy);
    if (!ox || !oy)
        throw ValueError("align: the target origin (" + num(target.x0) + ", " + num(target.y0) +
                         ") is " + fraction(fx) + " x " + fraction(fy) +
                         " cells off the model's cell corners; align moves a model by whole "
                         "cells only, so resample it onto the target grid instead");
    Grid2D out = target;
    if (out.srs.empty())
        out.srs = g.srs;
    const auto flags = grid.cellFlags();
    auto result =
        buildStackGrid(specLike(grid, out, grid.zBase(), grid.materials()), [&](std::uint64_t cell,
                                                                                StackSink& sink) {
            const auto c = out.cellIndex(cell);
            const std::int64_t si = std::int64_t(c.i) + *ox, sj = std::int64_t(c.j) + *oy;
            if (si < 0 || sj < 0 || si >= std::int64_t(g.nx) || sj >= std::int64_t(g.ny))
                return;
            const auto src = std::uint64_t(si) + std::uint64_t(g.nx) * std::uint64_t(sj);
            for (auto k = grid.offsets()[src]; k < grid.offsets()[src + 1]; ++k)
                sink.push(grid.materialIds()[k], grid.tops()[k], propertiesOf(grid, k));
            if (!flags.empty())
                sink.setFlags(flags[src]);
        });
    result.setVoxelSource(grid.voxelSource()); // heights are unchanged
    return result;
}

StackGrid align(const StackGrid& grid, const StackGrid& target) {
    return align(grid, target.grid());
}

MaterialMerge mergeMaterials(const MaterialTable& a, const MaterialTable& b) {
    MaterialMerge m{a, std::vector<MaterialId>(b.size(), kUnknownMaterial)};
    for (std::size_t id = 1; id < b.size(); ++id) {
        const auto& mat = b.entries()[id];
        std::optional<MaterialId> same;
        for (std::size_t k = 1; k < m.table.size() && !same; ++k)
            if (m.table.entries()[k].name == mat.name && m.table.entries()[k].code == mat.code)
                same = MaterialId(k);
        m.remap[id] = same ? *same : m.table.add(mat);
    }
    return m;
}

StackGrid remapMaterials(const StackGrid& grid, std::span<const MaterialId> remap,
                         const MaterialTable& table) {
    if (remap.size() < grid.materials().size())
        throw ValueError("remapMaterials: the remap has " + std::to_string(remap.size()) +
                         " entries but the model has " + std::to_string(grid.materials().size()) +
                         " materials; give one new id per material id");
    for (std::size_t id = 0; id < grid.materials().size(); ++id)
        if (!table.contains(remap[id]))
            throw ValueError("remapMaterials: material " + std::to_string(id) + " ('" +
                             grid.materials().entries()[id].name + "') maps to id " +
                             std::to_string(remap[id]) + ", which the new table (" +
                             std::to_string(table.size()) + " materials) does not have");
    const auto flags = grid.cellFlags();
    auto result = buildStackGrid(
        specLike(grid, grid.grid(), grid.zBase(), table), [&](std::uint64_t cell, StackSink& sink) {
            for (auto k = grid.offsets()[cell]; k < grid.offsets()[cell + 1]; ++k)
                sink.push(remap[grid.materialIds()[k]], grid.tops()[k], propertiesOf(grid, k));
            if (!flags.empty())
                sink.setFlags(flags[cell]);
        });
    result.setVoxelSource(grid.voxelSource()); // heights are unchanged
    return result;
}

StackGrid rebase(const StackGrid& grid, double newZBaseM) {
    if (!std::isfinite(newZBaseM))
        throw ValueError("rebase: the new z_base " + num(newZBaseM) +
                         " m is not a finite height; give metres above the vertical datum");
    const double shift = grid.zBase() - newZBaseM; // > 0: the new base lies below the old one
    const std::vector<float> noProperties(grid.properties().size(),
                                          std::numeric_limits<float>::quiet_NaN());
    const auto flags = grid.cellFlags();
    auto result =
        buildStackGrid(specLike(grid, grid.grid(), newZBaseM, grid.materials()),
                       [&](std::uint64_t cell, StackSink& sink) {
                           const auto b = grid.offsets()[cell], e = grid.offsets()[cell + 1];
                           // An unknown first interval simply extends down to the new base.
                           if (shift > 0 && b < e && grid.materialIds()[b] != kUnknownMaterial)
                               sink.push(kUnknownMaterial, float(shift), noProperties);
                           for (auto k = b; k < e; ++k) {
                               const double top = double(grid.tops()[k]) + shift;
                               if (top <= 0)
                                   continue; // at or below the new base: cut away
                               sink.push(grid.materialIds()[k], float(top), propertiesOf(grid, k));
                           }
                           if (!flags.empty())
                               sink.setFlags(flags[cell]);
                       });
    // The source voxels still describe the model when the base moved by whole voxels.
    if (const auto& src = grid.voxelSource()) {
        const auto layers = wholeNumber(shift / src->dz);
        if (layers && std::int64_t(src->nz) + *layers > 0) {
            auto moved = *src;
            moved.nz = std::uint32_t(std::int64_t(src->nz) + *layers);
            result.setVoxelSource(moved);
        }
    }
    return result;
}

} // namespace strata::algebra
