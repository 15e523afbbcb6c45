// The streaming form of the x-fastest encoder: slabs arrive one at a time (as a reader gets
// them from a z-major file), only the previous slab is kept.

#include "EncodingDetail.hpp"

#include "strata/util/Error.hpp"

#include <omp.h>
#include <string>

namespace strata {

struct SlabStackEncoder::Impl {
    VoxelGeometry geometry;
    VoxelType type;
    std::optional<std::int64_t> nodata;
    StackBuildOptions options;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
    std::vector<std::vector<detail::SlabEvent>> events;
    std::vector<detail::LabelSet> seen;
    std::vector<std::uint8_t> previous;
    std::uint32_t slabs = 0;

    template <class T> void scan(const std::uint8_t* cur) {
        const int n = int(ranges.size());
#pragma omp parallel for schedule(static, 1) num_threads(detail::threadCount(options))
        for (int p = 0; p < n; ++p)
            detail::scanSlabPair<T>(previous.data(), cur, ranges[std::size_t(p)].first,
                                    ranges[std::size_t(p)].second, slabs, events[std::size_t(p)],
                                    seen[std::size_t(p)]);
    }
    template <class T> void close() {
        for (std::size_t p = 0; p < ranges.size(); ++p)
            detail::closeTopSlab<T>(previous.data(), geometry.nz, nodata, ranges[p].first,
                                    ranges[p].second, events[p], seen[p]);
    }
    template <class F> void dispatch(F&& f) {
        switch (type) {
        case VoxelType::Int8: f(std::int8_t{}); break;
        case VoxelType::UInt8: f(std::uint8_t{}); break;
        case VoxelType::Int16: f(std::int16_t{}); break;
        case VoxelType::UInt16: f(std::uint16_t{}); break;
        case VoxelType::Int32: f(std::int32_t{}); break;
        }
    }
};

SlabStackEncoder::SlabStackEncoder(VoxelGeometry geometry, VoxelType type,
                                   std::optional<std::int64_t> nodata, StackBuildOptions options)
    : m_impl(std::make_unique<Impl>()) {
    geometry.validate();
    auto& m = *m_impl;
    m.geometry = std::move(geometry);
    m.type = type;
    m.nodata = nodata;
    m.options = std::move(options);
    const auto cells = m.geometry.grid.cellCount();
    std::size_t pieces = std::max<std::size_t>(detail::threadCount(m.options),
                                               std::size_t(cells >> 31) + 1);
    m.ranges = detail::splitCells(cells, pieces);
    m.events.resize(m.ranges.size());
    m.seen.assign(m.ranges.size(), detail::LabelSet(type));
}

SlabStackEncoder::~SlabStackEncoder() = default;

std::uint32_t SlabStackEncoder::slabsAdded() const { return m_impl->slabs; }

void SlabStackEncoder::addSlab(std::span<const std::uint8_t> slab) {
    auto& m = *m_impl;
    const auto bytes = m.geometry.grid.cellCount() * voxelTypeSize(m.type);
    if (slab.size() != bytes)
        throw ValueError("slab " + std::to_string(m.slabs) + ": " + std::to_string(slab.size()) +
                         " bytes, expected " + std::to_string(bytes));
    if (m.slabs >= m.geometry.nz)
        throw ValueError("more than the " + std::to_string(m.geometry.nz) + " slabs of the volume");
    if (m.slabs > 0)
        m.dispatch([&](auto tag) { m.scan<decltype(tag)>(slab.data()); });
    m.previous.assign(slab.begin(), slab.end());
    ++m.slabs;
    reportProgress(m.options.progress, "encoding", double(m.slabs) / double(m.geometry.nz));
}

StackGrid SlabStackEncoder::finish(const Legend& legend) {
    auto& m = *m_impl;
    if (m.slabs != m.geometry.nz)
        throw ValueError("only " + std::to_string(m.slabs) + " of " +
                         std::to_string(m.geometry.nz) + " slabs were given");
    m.dispatch([&](auto tag) { m.close<decltype(tag)>(); });
    std::vector<detail::ChunkRuns> chunks(m.ranges.size());
    for (std::size_t p = 0; p < m.ranges.size(); ++p) {
        chunks[p].firstCell = m.ranges[p].first;
        chunks[p].endCell = m.ranges[p].second;
        detail::eventsToRuns(m.events[p], chunks[p]);
        if (p > 0) m.seen[0].merge(m.seen[p]);
    }
    return detail::assembleStacks(m.geometry, m.type, m.nodata, chunks, m.seen[0], legend,
                                  m.options);
}

} // namespace strata
