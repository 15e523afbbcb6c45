#include "Relabel.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace strata::algebra::detail {

namespace {

// The result's table: unknown, then the materials of `extended` marked used, in id order;
// `compact` maps extended ids to result ids.
MaterialTable compactTable(const MaterialTable& extended, const std::vector<char>& used,
                           std::vector<MaterialId>& compact) {
    compact.assign(extended.size(), kUnknownMaterial);
    MaterialTable table;
    table.set(kUnknownMaterial, extended.at(kUnknownMaterial));
    for (std::size_t id = 1; id < extended.size(); ++id)
        if (used[id]) compact[id] = table.add(extended.at(MaterialId(id)));
    return table;
}

float stackTopOf(const StackGrid& grid, std::uint64_t cell) {
    const auto& offsets = grid.offsets();
    return offsets[cell + 1] > offsets[cell] ? grid.tops()[offsets[cell + 1] - 1] : 0.0f;
}

// Marks the fill material used if some stack ends below the fill height.
void markFill(const StackGrid& grid, const std::optional<Fill>& fill, std::vector<char>& used) {
    if (!fill) return;
    for (std::uint64_t c = 0; c < grid.cellCount() && !used[fill->material]; ++c)
        if (stackTopOf(grid, c) < fill->top) used[fill->material] = 1;
}

// Without property columns a relabelled stack is its runs of equal result material, less
// the unknown runs at its top (the builder's canonical form): counted in one parallel pass
// and written in a second straight into the result's arrays, without the builder's chunk
// buffers and copies (on dataset B they cost as much as the relabelling). Empty if a top
// does not rise from 0 or is not finite: the builder then names the interval.
template <class IdOf>
std::optional<StackGrid> relabelRuns(const StackGrid& grid, const MaterialTable& table, IdOf idOf,
                                     const std::optional<Fill>& fill, MaterialId fillId) {
    const auto& offsets = grid.offsets();
    const auto tops = grid.tops();
    const auto cells = std::int64_t(grid.cellCount());
    // Calls fn(material, top) for each interval of cell c that has thickness, then for the
    // fill if the stack ends below it; false if a top is bad.
    const auto walk = [&](std::uint64_t c, auto&& fn) {
        float last = 0.0f;
        for (auto k = offsets[c]; k < offsets[c + 1]; ++k) {
            const float t = tops[k];
            if (!(t >= last && t <= std::numeric_limits<float>::max())) return false;
            if (t == last) continue; // zero thickness
            last = t;
            fn(idOf(k), t);
        }
        if (fill && stackTopOf(grid, std::uint64_t(c)) < fill->top) fn(fillId, fill->top);
        return true;
    };
    std::vector<std::uint32_t> counts(std::size_t(cells), 0);
    bool valid = true;
#pragma omp parallel for schedule(static, 4096) if (cells > 16384) reduction(&& : valid)
    for (std::int64_t c = 0; c < cells; ++c) {
        std::uint32_t runs = 0, known = 0;
        MaterialId previous = kUnknownMaterial;
        valid = walk(std::uint64_t(c), [&](MaterialId m, float) {
            if (runs == 0 || m != previous) ++runs, previous = m;
            if (m != kUnknownMaterial) known = runs;
        }) && valid;
        counts[std::size_t(c)] = known;
    }
    if (!valid) return std::nullopt;
    std::uint64_t total = 0;
    for (auto n : counts) total += n;
    OffsetArray out(std::size_t(cells) + 1, offsetWidthFor(total));
    total = 0;
    for (std::int64_t c = 0; c < cells; ++c) {
        out.set(std::size_t(c), total);
        total += counts[std::size_t(c)];
    }
    out.set(std::size_t(cells), total);
    std::vector<MaterialId> material(total);
    std::vector<float> top(total);
#pragma omp parallel for schedule(static, 4096) if (cells > 16384)
    for (std::int64_t c = 0; c < cells; ++c) {
        const std::uint64_t first = out[std::size_t(c)], n = counts[std::size_t(c)];
        std::uint64_t written = 0;
        walk(std::uint64_t(c), [&](MaterialId m, float t) {
            if (written == 0 || m != material[first + written - 1]) {
                if (written == n) return; // the unknown runs at the top are left out
                material[first + written++] = m;
            }
            top[first + written - 1] = t;
        });
    }
    StackGrid result(grid.grid(), grid.zBase(), table, std::move(out), std::move(material),
                     std::move(top));
    const auto flags = grid.cellFlags();
    result.setCellFlags({flags.begin(), flags.end()});
    return result;
}

// Rebuilds the grid with result id `idOf(k)` for interval k (already compacted).
template <class IdOf>
StackGrid rebuild(const StackGrid& grid, MaterialTable table,
                  std::span<const std::size_t> keepColumns, IdOf idOf,
                  std::optional<Fill> fill, MaterialId fillId) {
    if (keepColumns.empty())
        if (auto runs = relabelRuns(grid, table, idOf, fill, fillId)) {
            runs->setVoxelSource(grid.voxelSource());
            return std::move(*runs);
        }
    StackBuildSpec spec;
    spec.grid = grid.grid();
    spec.zBase = grid.zBase();
    spec.materials = std::move(table);
    spec.intervalHint = grid.intervalCount();
    for (auto c : keepColumns)
        spec.properties.push_back({grid.properties()[c].name, grid.properties()[c].unit});
    const auto flags = grid.cellFlags();
    spec.cellFlags = !flags.empty();
    const auto& columns = grid.properties();
    const auto& offsets = grid.offsets();
    const auto tops = grid.tops();
    auto result = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        const auto b = offsets[cell], e = offsets[cell + 1];
        if (keepColumns.empty()) {
            for (auto k = b; k < e; ++k) sink.push(idOf(k), tops[k]);
            if (fill && stackTopOf(grid, cell) < fill->top) sink.push(fillId, fill->top);
        } else {
            thread_local std::vector<float> values;
            values.resize(keepColumns.size());
            for (auto k = b; k < e; ++k) {
                const MaterialId m = idOf(k);
                for (std::size_t p = 0; p < keepColumns.size(); ++p)
                    values[p] = m == kUnknownMaterial ? 0.0f : columns[keepColumns[p]].values[k];
                sink.push(m, tops[k], values);
            }
            if (fill && stackTopOf(grid, cell) < fill->top) {
                std::fill(values.begin(), values.end(), 0.0f);
                sink.push(fillId, fill->top, values);
            }
        }
        if (!flags.empty()) sink.setFlags(flags[cell]);
    });
    result.setVoxelSource(grid.voxelSource());
    return result;
}

} // namespace

StackGrid buildRelabelled(const StackGrid& grid, const MaterialTable& extended,
                          std::span<const std::size_t> keepColumns,
                          const IntervalMaterial& materialOf, std::optional<Fill> fill) {
    const std::int64_t n = std::int64_t(grid.intervalCount());
    std::vector<MaterialId> mapped(static_cast<std::size_t>(n));
    std::exception_ptr failure;
#pragma omp parallel for schedule(static) if (n > 65536)
    for (std::int64_t k = 0; k < n; ++k) {
        try {
            mapped[std::size_t(k)] = materialOf(std::uint64_t(k));
        } catch (...) {
#pragma omp critical(strata_relabel_failure)
            if (!failure)
                failure = std::current_exception();
        }
    }
    if (failure)
        std::rethrow_exception(failure);

    std::vector<char> used(extended.size(), 0);
    for (auto m : mapped)
        used[m] = 1;
    markFill(grid, fill, used);
    std::vector<MaterialId> compact;
    auto table = compactTable(extended, used, compact);
    return rebuild(
        grid, std::move(table), keepColumns,
        [&](std::uint64_t k) { return compact[mapped[k]]; }, fill,
        fill ? compact[fill->material] : kUnknownMaterial);
}

StackGrid buildRelabelled(const StackGrid& grid, const MaterialTable& extended,
                          std::span<const std::size_t> keepColumns,
                          std::span<const MaterialId> byMaterial, std::optional<Fill> fill) {
    std::vector<char> present(grid.materials().size(), 0);
    for (auto m : grid.materialIds()) present[m] = 1;
    std::vector<char> used(extended.size(), 0);
    for (std::size_t m = 0; m < present.size(); ++m)
        if (present[m]) used[byMaterial[m]] = 1;
    markFill(grid, fill, used);
    std::vector<MaterialId> compact;
    auto table = compactTable(extended, used, compact);
    std::vector<MaterialId> lut(byMaterial.size());
    for (std::size_t m = 0; m < lut.size(); ++m) lut[m] = compact[byMaterial[m]];
    const auto materials = grid.materialIds();
    return rebuild(
        grid, std::move(table), keepColumns, [&](std::uint64_t k) { return lut[materials[k]]; },
        fill, fill ? compact[fill->material] : kUnknownMaterial);
}

std::size_t propertyIndex(const StackGrid& grid, std::string_view name,
                          std::string_view operation) {
    const auto& columns = grid.properties();
    std::vector<std::string> names;
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (columns[c].name == name)
            return c;
        names.push_back(columns[c].name);
    }
    std::string message =
        std::string(operation) + ": the model has no property \"" + std::string(name) + "\"";
    if (names.empty()) {
        message += "; it has no property columns at all";
    } else if (auto near = closestMatch(name, names)) {
        message += "; did you mean \"" + *near + "\"?";
    } else {
        message += "; its properties are";
        for (std::size_t c = 0; c < names.size(); ++c)
            message += std::string(c ? ", " : " ") + "\"" + names[c] + "\"";
    }
    throw ValueError(message);
}

} // namespace strata::algebra::detail
