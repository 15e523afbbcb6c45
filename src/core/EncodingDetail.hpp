#pragma once
// Private to core: the pieces shared by the in-memory and the streaming voxel encoders.

#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/core/VoxelVolume.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <optional>
#include <unordered_set>
#include <vector>

namespace strata::detail {

/// Runs of one contiguous range of cells, stack after stack: run r has label[r] and ends
/// (exclusive voxel index) at end[r]; count[c - firstCell] runs belong to cell c.
struct ChunkRuns {
    std::uint64_t firstCell = 0;       ///< first cell of the range
    std::uint64_t endCell = 0;         ///< one past the last cell
    std::vector<std::int32_t> label;   ///< raw voxel label of each run
    std::vector<std::uint32_t> end;    ///< voxel index one past the run's top voxel
    std::vector<std::uint32_t> count;  ///< runs per cell of the range
};

/// The set of labels seen: a bitmap for 8- and 16-bit types, a hash set for 32-bit ones.
class LabelSet {
  public:
    explicit LabelSet(VoxelType type);
    void insert(std::int32_t label) {
        if (m_useBitmap)
            m_bits[std::size_t(std::int64_t(label) - m_min)] = 1;
        else
            m_set.insert(label);
    }
    void merge(const LabelSet& other);
    std::vector<std::int64_t> sorted() const;

  private:
    bool m_useBitmap;
    std::int64_t m_min;
    std::vector<std::uint8_t> m_bits;
    std::unordered_set<std::int32_t> m_set;
};

/// Split [0, cellCount) into about `pieces` contiguous ranges.
std::vector<std::pair<std::uint64_t, std::uint64_t>> splitCells(std::uint64_t cellCount,
                                                                std::size_t pieces);
/// Number of threads for the options (0 = all).
unsigned threadCount(const StackBuildOptions& options);

/// Turn the runs of every chunk into the final StackGrid: materials from labels (nodata ->
/// unknown) and the legend, offsets, float tops. Consumes the chunks.
StackGrid assembleStacks(const VoxelGeometry& geometry, VoxelType type,
                         std::optional<std::int64_t> nodata, std::vector<ChunkRuns>& chunks,
                         const LabelSet& labels, const Legend& legend,
                         const StackBuildOptions& options);

/// Load a voxel label of type T from raw bytes, widened to int32.
template <class T> inline std::int32_t loadLabel(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return std::int32_t(v);
}

/// First index i in [0, n) with a[i] != b[i] (compared as raw bytes of `width`-byte
/// elements), or n. Equal stretches cost one vector compare per 16 bytes (SSE2, part of every
/// x86-64 CPU); elsewhere 8-byte words.
inline std::size_t firstDifference(const std::uint8_t* a, const std::uint8_t* b, std::size_t n,
                                   std::size_t width) {
    const std::size_t bytes = n * width;
    std::size_t s = 0;
#if defined(__SSE2__)
    for (; s + 32 <= bytes; s += 32) {
        __m128i a0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + s));
        __m128i b0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + s));
        __m128i a1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + s + 16));
        __m128i b1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + s + 16));
        auto eq0 = std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(a0, b0)));
        auto eq1 = std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(a1, b1)));
        std::uint32_t diff = ~(eq0 | (eq1 << 16));
        if (diff) return (s + std::size_t(__builtin_ctz(diff))) / width;
    }
    if (s + 16 <= bytes) {
        __m128i a0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + s));
        __m128i b0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + s));
        auto diff = ~std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(a0, b0))) & 0xFFFFu;
        if (diff) return (s + std::size_t(__builtin_ctz(diff))) / width;
        s += 16;
    }
#endif
    if constexpr (std::endian::native == std::endian::little) {
        for (; s + 8 <= bytes; s += 8) {
            std::uint64_t x, y;
            std::memcpy(&x, a + s, 8);
            std::memcpy(&y, b + s, 8);
            // Little-endian: the lowest set bit of x ^ y is in the first differing byte.
            if (x != y) return (s + std::size_t(__builtin_ctzll(x ^ y) / 8)) / width;
        }
    }
    for (; s < bytes; ++s)
        if (a[s] != b[s]) return s / width;
    return n;
}

/// Length of the run of equal elements at the start of `p` (n elements of type T, n >= 1):
/// the first index whose element differs from p[0], or n. Compares 32 bytes per step against
/// the broadcast first element, so a run costs one load per 16 bytes.
template <class T> inline std::size_t runLength(const std::uint8_t* p, std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    std::size_t s = sizeof(T);
#if defined(__SSE2__)
    T first;
    std::memcpy(&first, p, sizeof(T));
    __m128i pattern;
    if constexpr (sizeof(T) == 1) pattern = _mm_set1_epi8(char(first));
    else if constexpr (sizeof(T) == 2) pattern = _mm_set1_epi16(short(first));
    else pattern = _mm_set1_epi32(int(first));
    for (; s + 32 <= bytes; s += 32) {
        __m128i a0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s));
        __m128i a1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s + 16));
        auto eq0 = std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(a0, pattern)));
        auto eq1 = std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(a1, pattern)));
        std::uint32_t diff = ~(eq0 | (eq1 << 16));
        // s stays a multiple of sizeof(T) only in element units; the byte found is inside
        // the first differing element.
        if (diff) return (s + std::size_t(__builtin_ctz(diff))) / sizeof(T);
    }
#endif
    for (; s < bytes; s += sizeof(T))
        if (std::memcmp(p + s, p, sizeof(T)) != 0) return s / sizeof(T);
    return n;
}

/// Events of an x-fastest scan: a run of `label` in local cell `cell` ends below voxel `end`.
struct SlabEvent {
    std::uint32_t cell;
    std::uint32_t end;
    std::int32_t label;
};

template <class T>
void scanSlabPair(const std::uint8_t* below, const std::uint8_t* above, std::uint64_t c0,
                  std::uint64_t c1, std::uint32_t k, std::vector<SlabEvent>& events,
                  LabelSet& seen) {
    std::uint64_t c = c0;
    while (c < c1) {
        c += firstDifference(above + c * sizeof(T), below + c * sizeof(T), c1 - c, sizeof(T));
        if (c >= c1) break;
        std::int32_t label = loadLabel<T>(below + c * sizeof(T));
        events.push_back({std::uint32_t(c - c0), k, label});
        seen.insert(label);
        ++c;
    }
}

template <class T>
void closeTopSlab(const std::uint8_t* top, std::uint32_t nz, std::optional<std::int64_t> nodata,
                  std::uint64_t c0, std::uint64_t c1, std::vector<SlabEvent>& events,
                  LabelSet& seen) {
    for (auto c = c0; c < c1; ++c) {
        std::int32_t label = loadLabel<T>(top + c * sizeof(T));
        if (nodata && label == *nodata) continue;
        events.push_back({std::uint32_t(c - c0), nz, label});
        seen.insert(label);
    }
}

/// Sort the events of one chunk by cell (stable), into runs.
void eventsToRuns(std::vector<SlabEvent>& events, ChunkRuns& out);

} // namespace strata::detail
