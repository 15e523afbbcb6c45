#pragma once
/// @file RayBounds.hpp
/// @brief What ray casting a QuadStack directly needs beyond the QuadStack (thesis 7.3): the
/// top level of a min-max mipmap of every entry's heightfield over its node, the highest top
/// of every node (empty space above it is skipped whole), and every node's effective gstack:
/// its ancestors' terminal entries and its own entries in height order, which partition every
/// column of the node (a *-interval stands for what its children hold). Built when a renderer
/// needs it; a QuadStack that is only sampled never carries it.

#include "strata/quadstack/QuadStack.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace strata::quadstack {

/// Bounds and effective gstacks of a QuadStack for ray casting.
struct RayBounds {
    std::vector<float> nodeTop;                ///< per node: highest stack top, metres above z_base
    /// Per cell (row-major): its stack's top, metres above z_base (0 if empty): the finest
    /// level of the top surface's max mipmap, so that a ray over a cell is skipped without
    /// decoding a height.
    std::vector<float> cellTop;
    std::vector<float> entryMin;               ///< per entry: lowest height over its node
    std::vector<float> entryMax;               ///< per entry: highest height over its node
    std::vector<std::uint32_t> effectiveBegin; ///< per node + 1: offsets into `effective`
    /// Entry ids, bottom to top, node after node; internal nodes only (a leaf's follows from
    /// its parent's by effectiveGstack, where a ray meets it: leaves are most nodes).
    std::vector<std::uint32_t> effective;
    /// The effective gstack of internal node n (empty for a leaf).
    std::span<const std::uint32_t> effectiveOf(std::uint32_t n) const {
        return {effective.data() + effectiveBegin[n], effectiveBegin[n + 1] - effectiveBegin[n]};
    }
    /// Bytes of all arrays.
    std::uint64_t bytes() const {
        return 4 * (nodeTop.size() + cellTop.size() + entryMin.size() + entryMax.size() +
                    effectiveBegin.size() + effective.size());
    }
};

/// The effective gstack of node `node` (rectangle `rect`) from its parent's `parentEffective`
/// into `out`: the parent's terminal entries and the node's own in height order; a node
/// without entries keeps the parent's list, *-intervals included.
void effectiveGstack(const QuadStack& qs, std::span<const std::uint32_t> parentEffective,
                     std::uint32_t node, const CellRect& rect, std::vector<std::uint32_t>& out);

/// Compute the bounds of a validated QuadStack (all threads).
RayBounds computeRayBounds(const QuadStack& qs);

/// computeRayBounds(qs).bytes() without computing them: the array sizes follow from the tree
/// and the entries' materials alone (an effective gstack holds its parent's terminal entries
/// and the node's own, or the parent's whole list when the node has none), so no heightfield
/// is decoded. For reports (`strata info`) of a validated QuadStack.
std::uint64_t rayBoundsBytes(const QuadStack& qs);

} // namespace strata::quadstack
