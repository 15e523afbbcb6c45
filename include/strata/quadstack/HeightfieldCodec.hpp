#pragma once
/// @file HeightfieldCodec.hpp
/// @brief The heightfield block codec of thesis 5.2.4 and figure 7.20: a heightfield is cut
/// into fixed-size blocks; each block keeps a base value and a bit width, and its values are
/// packed as deltas of that many bits. Blocks and the values inside a block are laid out in
/// Morton order; a value is read with two reads (its block descriptor, its packed delta).
/// All heightfields of a QuadStack live in one pool of 32-bit words (one GPU buffer, one
/// NetCDF variable).

#include <cstdint>
#include <span>
#include <vector>

namespace strata::quadstack {

/// How a heightfield's integers map back to heights.
enum class HeightMode : std::uint8_t {
    Grid = 0,      ///< height = float(n * step): lossless for heights on the pool's vertical grid
    FloatBits = 1, ///< n is the float's order-preserving bit pattern: lossless for any float
};

/// Bytes used by the parts of a pool.
struct HeightfieldBytes {
    std::uint64_t headerBytes = 0;     ///< per-heightfield headers and the index of headers
    std::uint64_t descriptorBytes = 0; ///< block descriptors (base, bit width, address)
    std::uint64_t dataBytes = 0;       ///< packed deltas
    /// Sum of the parts, bytes.
    std::uint64_t total() const { return headerBytes + descriptorBytes + dataBytes; }
};

/// Every heightfield of a QuadStack, compressed, with random access. Heights are float metres
/// above z_base, as in a StackGrid; encoding is always lossless (a heightfield whose heights are
/// not all on the pool's grid is stored in FloatBits mode).
class HeightfieldPool {
  public:
    /// A pool of heightfields on the vertical grid `stepM` metres (0: no grid, every heightfield
    /// in FloatBits mode) with square blocks of `blockSize` x `blockSize` values (1..64).
    /// Throws ValueError for a negative or non-finite step or a block size out of range.
    HeightfieldPool(double stepM, std::uint32_t blockSize);

    /// Encode a width x height heightfield given row-major (x fastest); returns its id (ids are
    /// 0, 1, 2, ... in the order of add). Throws ValueError for a non-finite height or a size
    /// of 0 or one that does not match `heights`.
    std::uint32_t add(std::uint32_t width, std::uint32_t height, std::span<const float> heights);
    /// The words add() would append for this heightfield, without adding it: const, so many
    /// threads can encode for one pool. Throws as add().
    std::vector<std::uint32_t> encode(std::uint32_t width, std::uint32_t height,
                                      std::span<const float> heights) const;
    /// Append words made by encode() of this pool (or one with the same step and block
    /// size); returns the new heightfield's id.
    std::uint32_t append(std::span<const std::uint32_t> encoded);
    /// Height at (x, y) of heightfield `id`, metres above z_base (x < width, y < height).
    float at(std::uint32_t id, std::uint32_t x, std::uint32_t y) const;
    /// Decode a whole heightfield row-major into `out` (width * height values).
    void decode(std::uint32_t id, std::span<float> out) const;
    /// The integers n of heightfield `id` row-major into `out` (width * height values): Grid
    /// multiples of the step or FloatBits patterns, a form that compresses well in files.
    void integers(std::uint32_t id, std::span<std::int64_t> out) const;
    /// add() of the heightfield whose integers() in `mode` are `n`; returns its id. Throws
    /// ValueError unless encoding those heights gives back exactly this mode and these
    /// integers (so that a pool rebuilt from integers() equals the original).
    std::uint32_t addIntegers(std::uint32_t width, std::uint32_t height, HeightMode mode,
                              std::span<const std::int64_t> n);

    /// Number of heightfields.
    std::uint32_t size() const;
    /// Width of heightfield `id`, values.
    std::uint32_t width(std::uint32_t id) const;
    /// Height (number of rows) of heightfield `id`, values.
    std::uint32_t height(std::uint32_t id) const;
    /// Mode heightfield `id` was stored in.
    HeightMode mode(std::uint32_t id) const;
    /// The vertical grid step, metres (0: none).
    double step() const { return m_step; }
    /// The block side, values.
    std::uint32_t blockSize() const { return m_block; }
    /// Bytes of headers, descriptors and data.
    HeightfieldBytes bytes() const;

    /// Word offset of each heightfield's header in words() (size() entries).
    std::span<const std::uint64_t> index() const { return m_index; }
    /// The pool's words: per heightfield a header, its block descriptors, then its data.
    std::span<const std::uint32_t> words() const { return m_words; }
    /// words() with each heightfield's block descriptors in row-major block order instead of
    /// Morton order (the packed data unchanged, so index() still applies): for a GPU, where a
    /// block's rank would cost a loop per height read; block (bx, by)'s descriptor is then
    /// number bx + ceil(width / blockSize) * by.
    std::vector<std::uint32_t> rowMajorDescriptorWords() const;
    /// Rebuild a pool from index() and words() as stored in a file. Checks every header,
    /// descriptor and address against the sizes given (throws ValueError naming the
    /// heightfield and the problem), so that at() never reads outside words.
    static HeightfieldPool fromStorage(double stepM, std::uint32_t blockSize,
                                       std::vector<std::uint64_t> index,
                                       std::vector<std::uint32_t> words);

    friend bool operator==(const HeightfieldPool&, const HeightfieldPool&) = default;

  private:
    /// Call visit(row-major index, n) for every value of heightfield `id`; ValueError unless
    /// `outSize` is its number of values.
    template <class Visit>
    void forEachValue(std::uint32_t id, std::size_t outSize, Visit&& visit) const;

    double m_step = 0.0;
    std::uint32_t m_block = 8;
    std::vector<std::uint64_t> m_index;
    std::vector<std::uint32_t> m_words;
};

} // namespace strata::quadstack
