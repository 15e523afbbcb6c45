#pragma once
/// @file QuadStackUpload.hpp
/// @brief A view of a QuadStack made for upload to a GPU, for ray casting it directly (thesis
/// 7.3): fixed-size records in 32-bit words that a shader indexes without pointers. Every
/// node carries its effective gstack, leaves included (a shader has no stack to merge its
/// parent's on the way down), its highest top and its first child; every entry its material,
/// heightfield and min-max bounds; every heightfield where its header is in the pool and the
/// origin of the rectangle it covers. The heightfield pool is the QuadStack's, compressed; only
/// its block descriptors are reordered.

#include "strata/quadstack/QuadStack.hpp"
#include "strata/quadstack/RayBounds.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace strata::quadstack {

/// Words per record of QuadStackUpload::nodes, ::entries and ::fields (one uvec4 each).
inline constexpr std::uint32_t kUploadRecordWords = 4;

/// The GPU records of a QuadStack.
struct QuadStackUpload {
    /// Per node: first child (0 for a leaf), first word of its effective gstack in
    /// `effective`, its length, and its highest top (float bits, metres above z_base).
    std::vector<std::uint32_t> nodes;
    /// Effective gstacks of every node, bottom to top (entry ids; *-intervals only in
    /// internal nodes).
    std::vector<std::uint32_t> effective;
    /// Per entry: material (kStar for a *-interval), heightfield id, lowest and highest
    /// height over its node (float bits, metres above z_base).
    std::vector<std::uint32_t> entries;
    /// Per heightfield: word offset of its header in `pool`, first column and first row of
    /// the rectangle it covers, and 0.
    std::vector<std::uint32_t> fields;
    /// The heightfield pool's words, compressed as the QuadStack holds them, with each
    /// heightfield's block descriptors in row-major order
    /// (HeightfieldPool::rowMajorDescriptorWords).
    std::vector<std::uint32_t> pool;
    /// Vertical grid step of Grid-mode heightfields, metres (0: none).
    double step = 0.0;
    /// Heightfield block side, values.
    std::uint32_t blockSize = 8;
    /// Bytes of every array, the pool included.
    std::uint64_t bytes() const {
        return 4 * (nodes.size() + effective.size() + entries.size() + fields.size() + pool.size());
    }
};

/// The upload view of a validated QuadStack and its bounds. Throws UnsupportedError when a
/// part cannot be addressed with 32-bit indices in a shader (a pool or effective list of
/// 2^32 words or more).
QuadStackUpload makeQuadStackUpload(const QuadStack& qs, const RayBounds& bounds);

} // namespace strata::quadstack
