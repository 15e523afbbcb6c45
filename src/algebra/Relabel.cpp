#include "Relabel.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace strata::algebra::detail {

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
    const auto& offsets = grid.offsets();
    const auto tops = grid.tops();
    auto stackTop = [&](std::uint64_t cell) {
        return offsets[cell + 1] > offsets[cell] ? tops[offsets[cell + 1] - 1] : 0.0f;
    };
    if (fill)
        for (std::uint64_t c = 0; c < grid.cellCount() && !used[fill->material]; ++c)
            if (stackTop(c) < fill->top)
                used[fill->material] = 1;
    std::vector<MaterialId> compact(extended.size(), kUnknownMaterial);
    MaterialTable table;
    table.set(kUnknownMaterial, extended.at(kUnknownMaterial));
    for (std::size_t id = 1; id < extended.size(); ++id)
        if (used[id])
            compact[id] = table.add(extended.at(MaterialId(id)));

    StackBuildSpec spec;
    spec.grid = grid.grid();
    spec.zBase = grid.zBase();
    spec.materials = table;
    for (auto c : keepColumns)
        spec.properties.push_back({grid.properties()[c].name, grid.properties()[c].unit});
    const auto flags = grid.cellFlags();
    spec.cellFlags = !flags.empty();
    const auto& columns = grid.properties();
    auto result = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        thread_local std::vector<float> values;
        values.resize(keepColumns.size());
        for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k) {
            const MaterialId m = compact[mapped[k]];
            for (std::size_t p = 0; p < keepColumns.size(); ++p)
                values[p] = m == kUnknownMaterial ? 0.0f : columns[keepColumns[p]].values[k];
            sink.push(m, tops[k], values);
        }
        if (fill && stackTop(cell) < fill->top) {
            std::fill(values.begin(), values.end(), 0.0f);
            sink.push(compact[fill->material], fill->top, values);
        }
        if (!flags.empty())
            sink.setFlags(flags[cell]);
    });
    result.setVoxelSource(grid.voxelSource());
    return result;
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
