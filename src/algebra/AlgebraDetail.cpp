#include "AlgebraDetail.hpp"

#include "strata/srs/Srs.hpp"
#include "strata/util/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <string>
#include <vector>

namespace strata::algebra::detail {

unsigned threadCount(unsigned requested) {
    return requested ? requested : unsigned(std::max(1, omp_get_max_threads()));
}

void requireMetricHorizontal(const Grid2D& grid, std::string_view operation) {
    if (grid.srs.empty())
        return;
    std::vector<srs::Axis> axes;
    try {
        auto parsed = srs::Srs::parse(grid.srs);
        axes.assign(parsed.axes().begin(), parsed.axes().end());
    } catch (const Error&) {
        return; // an identifier Strata cannot read says nothing about units: carried as is
    }
    for (const auto& a : axes)
        if (a.unit == "deg")
            throw UnsupportedError(std::string(operation) +
                                   " needs horizontal coordinates in metres, but the model's "
                                   "SRS " +
                                   grid.srs +
                                   " has them in degrees; reproject the model to a projected "
                                   "SRS (e.g. its UTM zone) first");
}

StackGrid withColumn(const StackGrid& base, const PropertySpec& column, const ColumnValues& fill,
                     unsigned threads) {
    std::vector<const PropertyColumn*> kept;
    for (const auto& p : base.properties())
        if (p.name != column.name) kept.push_back(&p);
    const auto flags = base.cellFlags();
    const auto& offsets = base.offsets();
    const auto cells = std::int64_t(base.cellCount());
    // One parallel pass fills the column and checks that the base is canonical: a new column
    // cannot merge intervals of a canonical grid (neighbours already differ in material or
    // another property) and cannot split them, so then the arrays are copied and only the
    // column is computed, instead of rebuilding every stack.
    std::vector<float> values(base.intervalCount());
    bool canonical = true;
#pragma omp parallel for schedule(static, 4096) num_threads(threadCount(threads)) if (cells > 16384) reduction(&& : canonical)
    for (std::int64_t c = 0; c < cells; ++c) {
        const auto b = offsets[std::uint64_t(c)], e = offsets[std::uint64_t(c) + 1];
        fill(std::uint64_t(c), b, std::span<float>(values.data() + b, e - b));
        canonical = canonical && base.isCanonicalStack(std::uint64_t(c));
    }
    if (canonical) {
        StackGrid grid(base.grid(), base.zBase(), base.materials(), base.offsets(),
                       {base.materialIds().begin(), base.materialIds().end()},
                       {base.tops().begin(), base.tops().end()});
        for (const auto* p : kept) grid.addProperty(*p);
        grid.addProperty({column.name, column.unit, std::move(values)});
        grid.setCellFlags({flags.begin(), flags.end()});
        grid.setVoxelSource(base.voxelSource());
        return grid;
    }
    StackBuildSpec spec;
    spec.grid = base.grid();
    spec.zBase = base.zBase();
    spec.materials = base.materials();
    spec.threads = threads;
    for (const auto* p : kept) spec.properties.push_back({p->name, p->unit});
    spec.properties.push_back(column);
    spec.cellFlags = !flags.empty();
    auto grid = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        thread_local std::vector<float> row;
        row.resize(kept.size() + 1);
        const std::uint64_t b = offsets[cell], e = offsets[cell + 1];
        for (std::uint64_t k = b; k < e; ++k) {
            for (std::size_t p = 0; p < kept.size(); ++p)
                row[p] = kept[p]->values[k];
            row.back() = values[k];
            sink.push(base.materialIds()[k], base.tops()[k], row);
        }
        if (!flags.empty())
            sink.setFlags(flags[cell]);
    });
    grid.setVoxelSource(base.voxelSource());
    return grid;
}

} // namespace strata::algebra::detail
