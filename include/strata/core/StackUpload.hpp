#pragma once
/// @file StackUpload.hpp
/// @brief A view of a StackGrid made for upload to a GPU: row bands ("tiles") whose offsets
/// are rebased to 32 bits, materials packed two per 32-bit word, per-cell top heights for
/// skipping empty space, and the highest top and largest stack cached.

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace strata {

/// One band of whole rows of the grid, with everything a shader reads for them.
struct UploadTile {
    std::uint32_t firstRow = 0;          ///< first grid row j of the band
    std::uint32_t rowCount = 0;          ///< number of rows in the band
    std::uint64_t firstInterval = 0;     ///< index of the band's first interval in the grid
    /// Offsets of the band's stacks relative to firstInterval: rowCount * nx + 1 entries.
    std::vector<std::uint32_t> offsets;
    /// Materials of the band's intervals, two per word: interval k (relative) is the low half
    /// of word k / 2 when k is even, the high half when odd. An odd count pads the last high
    /// half with 0, so a shader reading word k / 2 never reads past the buffer.
    std::vector<std::uint32_t> materialWords;
    /// Tops of the band's intervals, metres above z_base (a view into the grid's array).
    std::span<const float> tops;
    /// Number of intervals in the band.
    std::uint64_t intervalCount() const { return tops.size(); }
};

/// The whole grid as tiles plus the per-cell data every tile shares.
struct StackUpload {
    std::vector<UploadTile> tiles;   ///< row bands, south to north, covering every row
    std::vector<float> cellTop;      ///< per cell: its highest top, metres above z_base; 0 if empty
    float maxTop = 0.0f;             ///< highest top of all stacks, metres above z_base
    std::uint64_t maxStackSize = 0;  ///< largest number of intervals in one stack
    /// Bytes of every array this view owns (tops are the grid's and are counted once more by
    /// an upload, not here).
    std::uint64_t ownedBytes() const;
    /// The tile holding row j.
    std::size_t tileOfRow(std::uint32_t j) const;
};

/// Split `grid` into row bands of at most `maxIntervalsPerTile` intervals each (at least one
/// row per band; a single row over the limit throws ValueError naming the row, since a shader
/// cannot address it), rebasing offsets to 32 bits. `maxIntervalsPerTile` is at most 2^32 - 1.
StackUpload makeStackUpload(const StackGrid& grid,
                            std::uint64_t maxIntervalsPerTile = UINT32_MAX);

/// The material of interval k (relative to its tile) from packed words.
inline MaterialId unpackMaterial(std::span<const std::uint32_t> words, std::uint64_t k) {
    return MaterialId((words[k >> 1] >> ((k & 1u) * 16u)) & 0xffffu);
}

} // namespace strata
