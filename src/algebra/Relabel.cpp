#include "Relabel.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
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

// Rebuilds the grid with result id `idOf(k)` for interval k (already compacted).
template <class IdOf>
StackGrid rebuild(const StackGrid& grid, MaterialTable table,
                  std::span<const std::size_t> keepColumns, IdOf idOf,
                  std::optional<Fill> fill, MaterialId fillId) {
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
