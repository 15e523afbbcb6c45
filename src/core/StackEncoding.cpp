// Voxels -> stacks: every column is run-length encoded (thesis 3.3.1), O(n), in parallel over
// contiguous cell ranges, reading the volume in place (no transposed copy).

#include "EncodingDetail.hpp"
#include "StackAssembly.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <omp.h>
#include <string>

namespace strata::detail {

LabelSet::LabelSet(VoxelType type)
    : m_useBitmap(voxelTypeSize(type) <= 2), m_min(voxelTypeRange(type).first) {
    if (m_useBitmap) m_bits.assign(std::size_t(voxelTypeRange(type).second - m_min + 1), 0);
}

void LabelSet::merge(const LabelSet& other) {
    if (m_useBitmap)
        for (std::size_t k = 0; k < m_bits.size(); ++k) m_bits[k] |= other.m_bits[k];
    else
        m_set.insert(other.m_set.begin(), other.m_set.end());
}

std::vector<std::int64_t> LabelSet::sorted() const {
    std::vector<std::int64_t> out;
    if (m_useBitmap) {
        for (std::size_t k = 0; k < m_bits.size(); ++k)
            if (m_bits[k]) out.push_back(std::int64_t(k) + m_min);
    } else {
        out.assign(m_set.begin(), m_set.end());
        std::sort(out.begin(), out.end());
    }
    return out;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> splitCells(std::uint64_t cellCount,
                                                                std::size_t pieces) {
    pieces = std::max<std::size_t>(1, std::min<std::uint64_t>(pieces, cellCount));
    std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
    for (std::size_t p = 0; p < pieces; ++p)
        ranges.emplace_back(cellCount * p / pieces, cellCount * (p + 1) / pieces);
    return ranges;
}

unsigned threadCount(const StackBuildOptions& options) {
    return options.threads ? options.threads : unsigned(std::max(1, omp_get_max_threads()));
}

namespace {

/// Material table and label -> id lookup for the labels that occur or are in the legend.
struct LabelMapping {
    MaterialTable table;
    std::vector<std::int64_t> labels; // sorted; id = position + 1
    std::int64_t min = 0;
    std::vector<MaterialId> dense;    // for 8/16-bit types: id by label - min
    MaterialId idOf(std::int64_t label) const {
        if (!dense.empty()) return dense[std::size_t(label - min)];
        auto it = std::lower_bound(labels.begin(), labels.end(), label);
        return (it != labels.end() && *it == label) ? MaterialId(it - labels.begin() + 1)
                                                    : kUnknownMaterial;
    }
};

LabelMapping makeMapping(VoxelType type, std::optional<std::int64_t> nodata,
                         const LabelSet& seen, const Legend& legend) {
    LabelMapping m;
    auto [lo, hi] = voxelTypeRange(type);
    m.labels = seen.sorted();
    for (const auto& [label, material] : legend)
        if (label >= lo && label <= hi) m.labels.push_back(label);
    std::sort(m.labels.begin(), m.labels.end());
    m.labels.erase(std::unique(m.labels.begin(), m.labels.end()), m.labels.end());
    if (nodata) std::erase(m.labels, *nodata);
    if (m.labels.size() > 65535)
        throw ValueError("voxel volume has " + std::to_string(m.labels.size()) +
                         " distinct labels; at most 65535 materials are supported");
    for (auto label : m.labels) {
        Material mat;
        mat.code = std::to_string(label);
        auto it = legend.find(label);
        if (it != legend.end()) {
            mat.name = it->second.name.empty() ? mat.code : it->second.name;
            mat.colour = it->second.colour;
        } else {
            mat.name = mat.code;
        }
        m.table.add(std::move(mat));
    }
    if (voxelTypeSize(type) <= 2) {
        m.min = lo;
        m.dense.assign(std::size_t(hi - lo + 1), kUnknownMaterial);
        for (std::size_t k = 0; k < m.labels.size(); ++k)
            m.dense[std::size_t(m.labels[k] - lo)] = MaterialId(k + 1);
    }
    return m;
}

/// Encode the columns of cells [c0, c1) of a z-fastest volume.
template <class T>
void encodeColumns(const VoxelVolume& v, ChunkRuns& out, LabelSet& seen) {
    const std::uint32_t nz = v.geometry.nz;
    const bool hasNodata = v.nodata.has_value();
    const std::int32_t nodata = hasNodata ? std::int32_t(*v.nodata) : 0;
    out.count.assign(out.endCell - out.firstCell, 0);
    // Layered models have a few dozen runs per column at most: reserve so that push_back
    // rarely reallocates.
    out.label.reserve((out.endCell - out.firstCell) * 24);
    out.end.reserve((out.endCell - out.firstCell) * 24);
    for (auto c = out.firstCell; c < out.endCell; ++c) {
        const std::uint8_t* col = v.data.data() + c * nz * sizeof(T);
        std::uint32_t k0 = 0, runs = 0;
        while (k0 < nz) {
            std::uint32_t k1 =
                k0 + std::uint32_t(runLength<T>(col + std::size_t(k0) * sizeof(T), nz - k0));
            std::int32_t label = loadLabel<T>(col + k0 * sizeof(T));
            if (!(k1 == nz && hasNodata && label == nodata)) {
                out.label.push_back(label);
                out.end.push_back(k1);
                seen.insert(label);
                ++runs;
            }
            k0 = k1;
        }
        out.count[c - out.firstCell] = runs;
    }
}

} // namespace

void eventsToRuns(std::vector<SlabEvent>& events, ChunkRuns& out) {
    const auto cells = out.endCell - out.firstCell;
    out.count.assign(cells, 0);
    for (const auto& e : events) ++out.count[e.cell];
    std::vector<std::uint64_t> cursor(cells);
    std::uint64_t sum = 0;
    for (std::uint64_t c = 0; c < cells; ++c) {
        cursor[c] = sum;
        sum += out.count[c];
    }
    out.label.resize(events.size());
    out.end.resize(events.size());
    // Events come slab by slab, so a stable scatter keeps each stack bottom-up.
    for (const auto& e : events) {
        auto r = cursor[e.cell]++;
        out.label[r] = e.label;
        out.end[r] = e.end;
    }
    std::vector<SlabEvent>().swap(events);
}

namespace {
template <class T>
void encodeSlabs(const VoxelVolume& v, ChunkRuns& out, LabelSet& seen) {
    const std::uint64_t slab = v.geometry.grid.cellCount() * sizeof(T);
    const std::uint32_t nz = v.geometry.nz;
    std::vector<SlabEvent> events;
    for (std::uint32_t k = 1; k < nz; ++k)
        scanSlabPair<T>(v.data.data() + (k - 1) * slab, v.data.data() + k * slab, out.firstCell,
                        out.endCell, k, events, seen);
    closeTopSlab<T>(v.data.data() + (nz - 1) * slab, nz, v.nodata, out.firstCell, out.endCell,
                    events, seen);
    eventsToRuns(events, out);
}

template <class T> void encodeChunk(const VoxelVolume& v, ChunkRuns& out, LabelSet& seen) {
    if (v.order == VoxelOrder::ZFastest)
        encodeColumns<T>(v, out, seen);
    else
        encodeSlabs<T>(v, out, seen);
}

void dispatchChunk(const VoxelVolume& v, ChunkRuns& out, LabelSet& seen) {
    switch (v.type) {
    case VoxelType::Int8: encodeChunk<std::int8_t>(v, out, seen); break;
    case VoxelType::UInt8: encodeChunk<std::uint8_t>(v, out, seen); break;
    case VoxelType::Int16: encodeChunk<std::int16_t>(v, out, seen); break;
    case VoxelType::UInt16: encodeChunk<std::uint16_t>(v, out, seen); break;
    case VoxelType::Int32: encodeChunk<std::int32_t>(v, out, seen); break;
    }
}
} // namespace

StackGrid assembleStacks(const VoxelGeometry& geometry, VoxelType type,
                         std::optional<std::int64_t> nodata, std::vector<ChunkRuns>& chunks,
                         const LabelSet& labels, const Legend& legend,
                         const StackBuildOptions& options) {
    // Not buildStackGrid: runs of voxels are canonical by construction (neighbours differ in
    // label, nodata on top is gone), and converting them straight into the final arrays is
    // 1.5 times faster on dataset B than pushing them through sinks and copying those
    // (bench_stack_builder, bench_build). The offsets are the builder's prefix sum.
    auto mapping = makeMapping(type, nodata, labels, legend);
    const auto cells = geometry.grid.cellCount();
    std::vector<std::uint64_t> chunkStart(chunks.size() + 1, 0);
    for (std::size_t p = 0; p < chunks.size(); ++p)
        chunkStart[p + 1] = chunkStart[p] + chunks[p].label.size();
    const std::uint64_t total = chunkStart.back();
    OffsetArray offsets(cells + 1, offsetWidthFor(total, options.narrowOffsetLimit));
    std::vector<MaterialId> material(total);
    std::vector<float> top(total);
    const double dz = geometry.dz;
    const int nchunks = int(chunks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threadCount(options))
    for (int p = 0; p < nchunks; ++p) {
        auto& ch = chunks[std::size_t(p)];
        writeOffsets<std::uint32_t>(offsets, ch.firstCell, ch.count, chunkStart[std::size_t(p)]);
        const std::uint64_t base = chunkStart[std::size_t(p)];
        for (std::size_t r = 0; r < ch.label.size(); ++r) {
            auto id = (nodata && ch.label[r] == *nodata) ? kUnknownMaterial
                                                          : mapping.idOf(ch.label[r]);
            material[base + r] = id;
            top[base + r] = float(double(ch.end[r]) * dz);
        }
        std::vector<std::int32_t>().swap(ch.label);
        std::vector<std::uint32_t>().swap(ch.end);
    }
    offsets.set(cells, total);
    StackGrid g(geometry.grid, geometry.zBase, std::move(mapping.table), std::move(offsets),
                std::move(material), std::move(top));
    g.setVoxelSource(VoxelSource{dz, geometry.nz, type, nodata});
    return g;
}

} // namespace strata::detail

namespace strata {

StackGrid buildStacks(const VoxelVolume& volume, const StackBuildOptions& options) {
    volume.geometry.validate();
    if (volume.data.size() != volume.geometry.voxelCount() * voxelTypeSize(volume.type))
        throw ValueError("voxel volume: " + std::to_string(volume.data.size()) +
                         " bytes of labels for " + std::to_string(volume.geometry.voxelCount()) +
                         " voxels of " + std::string(voxelTypeName(volume.type)));
    const auto cells = volume.geometry.grid.cellCount();
    const unsigned threads = detail::threadCount(options);
    // More chunks than threads balance columns of unequal cost; x-fastest chunks must stay
    // under 2^32 cells each because events store local cell numbers in 32 bits.
    std::size_t pieces = std::size_t(threads) * 8;
    pieces = std::max<std::size_t>(pieces, std::size_t(cells >> 31) + 1);
    auto ranges = detail::splitCells(cells, pieces);
    std::vector<detail::ChunkRuns> chunks(ranges.size());
    std::vector<detail::LabelSet> seen(threads, detail::LabelSet(volume.type));
    const int n = int(ranges.size());
    std::size_t done = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int p = 0; p < n; ++p) {
        auto& ch = chunks[std::size_t(p)];
        ch.firstCell = ranges[std::size_t(p)].first;
        ch.endCell = ranges[std::size_t(p)].second;
        detail::dispatchChunk(volume, ch, seen[std::size_t(omp_get_thread_num())]);
#pragma omp critical(strata_progress)
        reportProgress(options.progress, "encoding", double(++done) / double(n));
    }
    for (std::size_t t = 1; t < seen.size(); ++t) seen[0].merge(seen[t]);
    return detail::assembleStacks(volume.geometry, volume.type, volume.nodata, chunks, seen[0],
                                  volume.legend, options);
}

} // namespace strata
