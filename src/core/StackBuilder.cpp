#include "strata/core/StackBuilder.hpp"

#include "StackAssembly.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

namespace strata {

StackSink::StackSink(std::size_t propertyCount, const Grid2D* grid)
    : m_grid(grid), m_values(propertyCount) {}

void StackSink::beginStack(std::uint64_t cell) {
    m_cell = cell;
    m_stackStart = m_material.size();
    m_lastTop = 0.0f;
    m_counts.push_back(0);
    m_flags.push_back(0);
}

void StackSink::endStack() {
    // Above the last top is unknown anyway, so an unknown interval at the top says nothing.
    while (m_material.size() > m_stackStart && m_material.back() == kUnknownMaterial) {
        m_material.pop_back();
        m_top.pop_back();
        for (auto& v : m_values) v.pop_back();
    }
    m_counts.back() = std::uint32_t(m_material.size() - m_stackStart);
}

void StackSink::throwBadTop(float top) const {
    std::string where = "cell " + std::to_string(m_cell);
    if (m_grid && m_grid->nx) {
        auto ij = m_grid->cellIndex(m_cell);
        where = "cell (" + std::to_string(ij.i) + ", " + std::to_string(ij.j) + ")";
    }
    // No push counter names the producer's interval: it would cost a store on every push. The
    // position in the built (canonical) stack is what the sink knows.
    const std::string what =
        std::isfinite(top) ? "is below the top under it (" + shortestDecimal(m_lastTop) +
                                 " m); tops must not decrease"
                           : "is not finite; tops must be finite numbers";
    throw ValueError(where + ", above the " + std::to_string(currentSize()) +
                     " interval(s) built so far: top " + shortestDecimal(top) + " m " + what);
}

/// Reads a sink's arrays for assembly (the sink keeps them private from producers).
struct StackSinkAccess {
    static const std::vector<std::uint32_t>& counts(const StackSink& s) { return s.m_counts; }
    static const std::vector<std::uint8_t>& flags(const StackSink& s) { return s.m_flags; }
    static const std::vector<MaterialId>& material(const StackSink& s) { return s.m_material; }
    static const std::vector<float>& top(const StackSink& s) { return s.m_top; }
    static const std::vector<std::vector<float>>& values(const StackSink& s) { return s.m_values; }
    static void reserve(StackSink& s, std::size_t stacks, std::size_t intervals) {
        s.m_counts.reserve(stacks);
        s.m_flags.reserve(stacks);
        s.m_material.reserve(intervals);
        s.m_top.reserve(intervals);
        for (auto& v : s.m_values) v.reserve(intervals);
    }
};

namespace {

unsigned threadsOf(const StackBuildSpec& spec) {
    return spec.threads ? spec.threads : unsigned(std::max(1, omp_get_max_threads()));
}

std::uint64_t chunkCells(const StackBuildSpec& spec, std::uint64_t cells, unsigned threads) {
    if (spec.cellsPerChunk) return spec.cellsPerChunk;
    // Several chunks per thread balance stacks of unequal cost; a floor keeps the per-chunk
    // overhead (a sink, a task) small against the work.
    return std::max<std::uint64_t>(1024, (cells + threads * 16 - 1) / (threads * 16));
}

} // namespace

StackBuildSpec specLike(const StackGrid& grid) {
    StackBuildSpec spec;
    spec.grid = grid.grid();
    spec.zBase = grid.zBase();
    spec.materials = grid.materials();
    for (const auto& c : grid.properties()) spec.properties.push_back({c.name, c.unit});
    spec.cellFlags = !grid.cellFlags().empty();
    return spec;
}

StackGrid buildStackGrid(const StackBuildSpec& spec, const StackProducer& producer) {
    spec.grid.validate();
    const std::uint64_t cells = spec.grid.cellCount();
    const unsigned threads = threadsOf(spec);
    const std::uint64_t per = chunkCells(spec, cells, threads);
    const std::int64_t nchunks = std::int64_t((cells + per - 1) / per);
    std::vector<StackSink> sinks;
    sinks.reserve(std::size_t(nchunks));
    for (std::int64_t p = 0; p < nchunks; ++p) sinks.emplace_back(spec.properties.size(), &spec.grid);
    std::vector<std::exception_ptr> errors{std::size_t(nchunks)};

    // Small grids run serially: on a loaded machine waking threads costs milliseconds.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (nchunks > 1)
    for (std::int64_t p = 0; p < nchunks; ++p) {
        auto& sink = sinks[std::size_t(p)];
        try {
            const auto end = std::min<std::uint64_t>(cells, std::uint64_t(p + 1) * per);
            const auto n = end - std::uint64_t(p) * per;
            // Growing the buffers by doubling cost ~8% of a relabelling; a hint sizes them once.
            if (spec.intervalHint)
                StackSinkAccess::reserve(
                    sink, n, std::size_t(double(spec.intervalHint) * double(n) / double(cells) * 1.05) + 16);
            for (auto c = std::uint64_t(p) * per; c < end; ++c) {
                sink.beginStack(c);
                producer(c, sink);
                sink.endStack();
            }
        } catch (...) {
            errors[std::size_t(p)] = std::current_exception();
        }
    }
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);

    std::vector<std::uint64_t> start(std::size_t(nchunks) + 1, 0);
    for (std::int64_t p = 0; p < nchunks; ++p)
        start[std::size_t(p) + 1] = start[std::size_t(p)] + sinks[std::size_t(p)].intervalCount();
    const std::uint64_t total = start.back();
    OffsetArray offsets(cells + 1, offsetWidthFor(total, spec.narrowOffsetLimit));
    std::vector<MaterialId> material(total);
    std::vector<float> top(total);
    std::vector<std::vector<float>> values(spec.properties.size(), std::vector<float>(total));
    std::vector<std::uint8_t> flags(spec.cellFlags ? cells : 0);
    std::vector<std::uint8_t> badMaterial(std::size_t(nchunks), 0);
    const auto nmat = spec.materials.size();

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (nchunks > 1)
    for (std::int64_t p = 0; p < nchunks; ++p) {
        auto& sink = sinks[std::size_t(p)];
        const auto& counts = StackSinkAccess::counts(sink);
        const auto& mats = StackSinkAccess::material(sink);
        const auto base = start[std::size_t(p)];
        const auto firstCell = std::uint64_t(p) * per;
        detail::writeOffsets<std::uint32_t>(offsets, firstCell, counts, base);
        MaterialId highest = 0;
        for (auto m : mats) highest = std::max(highest, m);
        if (!mats.empty() && highest >= nmat) badMaterial[std::size_t(p)] = 1;
        std::copy(mats.begin(), mats.end(), material.begin() + std::ptrdiff_t(base));
        const auto& tops = StackSinkAccess::top(sink);
        std::copy(tops.begin(), tops.end(), top.begin() + std::ptrdiff_t(base));
        const auto& vals = StackSinkAccess::values(sink);
        for (std::size_t q = 0; q < vals.size(); ++q)
            std::copy(vals[q].begin(), vals[q].end(), values[q].begin() + std::ptrdiff_t(base));
        if (spec.cellFlags) {
            const auto& f = StackSinkAccess::flags(sink);
            std::copy(f.begin(), f.end(), flags.begin() + std::ptrdiff_t(firstCell));
        }
        sink = StackSink(0); // free the chunk's memory as soon as it is copied
    }
    offsets.set(cells, total);
    for (std::int64_t p = 0; p < nchunks; ++p)
        if (badMaterial[std::size_t(p)])
            for (auto k = start[std::size_t(p)]; k < start[std::size_t(p) + 1]; ++k)
                if (material[k] >= nmat) {
                    std::uint64_t lo = 0, hi = cells; // the cell c with offsets[c] <= k < [c+1]
                    while (hi - lo > 1) {
                        auto mid = (lo + hi) / 2;
                        (offsets[mid] <= k ? lo : hi) = mid;
                    }
                    auto ij = spec.grid.cellIndex(lo);
                    throw ValueError("stack builder: cell (" + std::to_string(ij.i) + ", " +
                                     std::to_string(ij.j) + "), interval " +
                                     std::to_string(k - offsets[lo]) + ": material id " +
                                     std::to_string(material[k]) + " is not in the material table (" +
                                     std::to_string(nmat) + " materials)");
                }

    StackGrid g(spec.grid, spec.zBase, spec.materials, std::move(offsets), std::move(material),
                std::move(top));
    for (std::size_t q = 0; q < spec.properties.size(); ++q)
        g.addProperty({spec.properties[q].name, spec.properties[q].unit, std::move(values[q])});
    if (spec.cellFlags) g.setCellFlags(std::move(flags));
    return g;
}

} // namespace strata
