#include "strata/algebra/ObjectOps.hpp"

#include "Relabel.hpp"
#include "strata/algebra/MaterialRef.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace strata::algebra {

namespace {

std::vector<std::size_t> allColumns(const StackGrid& grid) {
    std::vector<std::size_t> keep(grid.properties().size());
    for (std::size_t c = 0; c < keep.size(); ++c)
        keep[c] = c;
    return keep;
}

// Cuts the intervals of `removed` out of every stack; the ones above settle by the thickness
// cut below them. The table keeps the used materials but `removed`, in id order.
StackGrid collapseOut(const StackGrid& grid, MaterialId removed) {
    const MaterialTable& source = grid.materials();
    std::vector<char> used(source.size(), 0);
    for (auto m : grid.materialIds())
        used[m] = 1;
    std::vector<MaterialId> compact(source.size(), kUnknownMaterial);
    MaterialTable table;
    table.set(kUnknownMaterial, source.at(kUnknownMaterial));
    for (std::size_t id = 1; id < source.size(); ++id)
        if (used[id] && id != removed)
            compact[id] = table.add(source.at(MaterialId(id)));

    StackBuildSpec spec = specLike(grid);
    spec.materials = table;
    const auto flags = grid.cellFlags();
    const auto& offsets = grid.offsets();
    const auto tops = grid.tops();
    const auto materials = grid.materialIds();
    const auto& columns = grid.properties();
    auto result = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        thread_local std::vector<float> values;
        values.resize(columns.size());
        double cut = 0.0, below = 0.0;
        for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k) {
            const double top = tops[k];
            if (materials[k] == removed) {
                cut += top - below;
            } else {
                for (std::size_t p = 0; p < columns.size(); ++p)
                    values[p] = columns[p].values[k];
                sink.push(compact[materials[k]], float(top - cut), values);
            }
            below = top;
        }
        if (!flags.empty())
            sink.setFlags(flags[cell]);
    });
    result.setVoxelSource(grid.voxelSource());
    return result;
}

// Union-find over interval numbers whose root is always the lowest number of its set, so the
// first interval of a body in storage order (cell, then height) is its root.
template <class Index> struct MinRootSets {
    std::vector<Index> parent;
    explicit MinRootSets(std::size_t n) : parent(n) {
        for (std::size_t k = 0; k < n; ++k)
            parent[k] = Index(k);
    }
    Index find(Index k) {
        while (parent[k] != k) {
            parent[k] = parent[parent[k]];
            k = parent[k];
        }
        return k;
    }
    void unite(Index a, Index b) {
        a = find(a);
        b = find(b);
        if (a == b)
            return;
        if (a < b)
            std::swap(a, b);
        parent[a] = b;
    }
};

template <class Index>
GeobodyResult label(const StackGrid& grid, const std::vector<char>& labelled,
                    const GeobodyOptions& options) {
    const Grid2D& g = grid.grid();
    const auto& offsets = grid.offsets();
    const auto tops = grid.tops();
    const auto materials = grid.materialIds();
    const std::size_t n = grid.intervalCount();
    MinRootSets<Index> sets(n);
    using Edge = std::pair<Index, Index>;

    // Intervals of stacks a and b that share material and a thickness > 0.
    auto scan = [&](std::uint64_t a, std::uint64_t b, std::vector<Edge>& out) {
        auto ia = offsets[a], ea = offsets[a + 1], ib = offsets[b], eb = offsets[b + 1];
        float botA = 0.0f, botB = 0.0f;
        while (ia < ea && ib < eb) {
            const float topA = tops[ia], topB = tops[ib];
            if (materials[ia] == materials[ib] && labelled[materials[ia]] &&
                std::max(botA, botB) < std::min(topA, topB))
                out.emplace_back(Index(ia), Index(ib));
            if (topA <= topB)
                botA = topA, ++ia;
            if (topB <= topA)
                botB = topB, ++ib;
        }
    };
    const bool eight = options.connectivity == Connectivity::Eight;
    const int threads = options.threads ? int(options.threads) : omp_get_max_threads();
    // Rows in blocks so the edge lists stay a bounded fraction of the model.
    const std::uint32_t block = std::max<std::uint32_t>(1, std::uint32_t(4 * threads));
    std::vector<std::vector<Edge>> edges(block);
    for (std::uint32_t j0 = 0; j0 < g.ny; j0 += block) {
        const std::uint32_t j1 = std::min(g.ny, j0 + block);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (n > 65536)
        for (std::int64_t jj = j0; jj < std::int64_t(j1); ++jj) {
            const auto j = std::uint32_t(jj);
            auto& out = edges[j - j0];
            out.clear();
            for (std::uint32_t i = 0; i < g.nx; ++i) {
                const std::uint64_t c = g.cellNumber({i, j});
                // Vertical neighbours: the next interval with thickness above (a zero-thickness
                // one between holds no volume and separates nothing).
                std::uint64_t below = UINT64_MAX;
                float bottom = 0.0f;
                for (auto k = offsets[c]; k < offsets[c + 1]; bottom = tops[k], ++k) {
                    if (!(tops[k] > bottom))
                        continue;
                    if (below != UINT64_MAX && materials[below] == materials[k] &&
                        labelled[materials[k]])
                        out.emplace_back(Index(below), Index(k));
                    below = k;
                }
                if (i + 1 < g.nx)
                    scan(c, c + 1, out);
                if (j + 1 < g.ny) {
                    scan(c, c + g.nx, out);
                    if (eight && i + 1 < g.nx)
                        scan(c, c + g.nx + 1, out);
                    if (eight && i > 0)
                        scan(c, c + g.nx - 1, out);
                }
            }
        }
        for (std::uint32_t j = j0; j < j1; ++j)
            for (const auto& [a, b] : edges[j - j0])
                sets.unite(a, b);
    }

    GeobodyResult result;
    std::vector<float> body(n, 0.0f);
    std::vector<std::uint32_t> bodyOf(n, 0);
    std::vector<std::uint64_t> lastCell;
    const double area = g.dx * g.dy;
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        float bottom = 0.0f;
        std::uint32_t under = 0; // body of the interval with thickness below, 0 if none
        for (auto k = offsets[c]; k < offsets[c + 1]; bottom = tops[k], ++k) {
            if (!(tops[k] > bottom))
                continue; // no volume: the output drops it, so it belongs to no body
            if (!labelled[materials[k]]) {
                under = 0;
                continue;
            }
            const Index root = sets.find(Index(k));
            if (root == Index(k)) {
                if (result.bodies.size() >= (1u << 24))
                    throw ValueError("labelGeobodies: the model has more than 16777216 "
                                     "bodies, more than the float \"body\" column holds "
                                     "exactly; label one material at a time or a smaller area");
                Geobody b;
                b.id = std::uint32_t(result.bodies.size() + 1);
                b.material = materials[k];
                b.zMinM = grid.zBase() + double(bottom);
                b.zMaxM = grid.zBase() + double(tops[k]);
                b.firstCell = g.cellIndex(c);
                result.bodies.push_back(b);
                lastCell.push_back(c);
                ++result.bodies.back().cells;
            }
            const std::uint32_t id = root == Index(k) ? result.bodies.back().id : bodyOf[root];
            bodyOf[k] = id;
            body[k] = float(id);
            Geobody& b = result.bodies[id - 1];
            b.volumeM3 += area * (double(tops[k]) - double(bottom));
            if (under != id)
                ++b.intervals; // else it continues the interval below (non-canonical input)
            under = id;
            if (lastCell[id - 1] != c)
                lastCell[id - 1] = c, ++b.cells;
            b.zMinM = std::min(b.zMinM, grid.zBase() + double(bottom));
            b.zMaxM = std::max(b.zMaxM, grid.zBase() + double(tops[k]));
        }
    }

    StackBuildSpec spec;
    spec.grid = g;
    spec.zBase = grid.zBase();
    spec.materials = grid.materials();
    spec.threads = options.threads;
    std::vector<std::size_t> keep;
    for (std::size_t p = 0; p < grid.properties().size(); ++p)
        if (grid.properties()[p].name != "body") {
            keep.push_back(p);
            spec.properties.push_back({grid.properties()[p].name, grid.properties()[p].unit});
        }
    spec.properties.push_back({"body", ""});
    const auto flags = grid.cellFlags();
    spec.cellFlags = !flags.empty();
    const auto& columns = grid.properties();
    result.grid = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        thread_local std::vector<float> values;
        values.resize(keep.size() + 1);
        for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k) {
            for (std::size_t p = 0; p < keep.size(); ++p)
                values[p] = columns[keep[p]].values[k];
            values[keep.size()] = body[k];
            sink.push(materials[k], tops[k], values);
        }
        if (!flags.empty())
            sink.setFlags(flags[cell]);
    });
    result.grid.setVoxelSource(grid.voxelSource());
    return result;
}

} // namespace

StackGrid extractMaterial(const StackGrid& grid, std::string_view material) {
    const MaterialId id = resolveMaterial(grid.materials(), material);
    std::vector<MaterialId> lut(grid.materials().size(), kUnknownMaterial);
    lut[id] = id;
    return detail::buildRelabelled(grid, grid.materials(), allColumns(grid),
                                   std::span<const MaterialId>(lut));
}

StackGrid removeMaterial(const StackGrid& grid, std::string_view material,
                         const RemoveOptions& options) {
    const MaterialId id = resolveMaterial(grid.materials(), material);
    if (id == kUnknownMaterial)
        throw ValueError("removeMaterial: \"" + std::string(material) +
                         "\" is the unknown material, which cannot be removed; name a material "
                         "of the model");
    if (options.collapse)
        return collapseOut(grid, id);
    std::vector<MaterialId> lut(grid.materials().size());
    for (std::size_t m = 0; m < lut.size(); ++m) lut[m] = MaterialId(m);
    lut[id] = kUnknownMaterial;
    return detail::buildRelabelled(grid, grid.materials(), allColumns(grid),
                                   std::span<const MaterialId>(lut));
}

GeobodyResult labelGeobodies(const StackGrid& grid, std::optional<std::string_view> material,
                             const GeobodyOptions& options) {
    std::vector<char> labelled(grid.materials().size(), material ? 0 : 1);
    labelled[kUnknownMaterial] = 0;
    if (material) {
        const MaterialId id = resolveMaterial(grid.materials(), *material);
        if (id == kUnknownMaterial)
            throw ValueError("labelGeobodies: \"" + std::string(*material) +
                             "\" is the unknown material, which forms no bodies; name a "
                             "material of the model");
        labelled[id] = 1;
    }
    if (grid.intervalCount() <= UINT32_MAX)
        return label<std::uint32_t>(grid, labelled, options);
    return label<std::uint64_t>(grid, labelled, options);
}

} // namespace strata::algebra
