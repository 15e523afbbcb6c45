#pragma once
/// @file GstackMatching.hpp
/// @brief Finding the common mapping of the attribute sequences of up to four sibling gstacks
/// (thesis 5.2.3, figure 5.5, algorithm 1) that has the most terminal intervals: a longest
/// common subsequence over the terminal symbols, found by dynamic programming instead of the
/// thesis's O((m!)^4) search.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace strata::quadstack {

/// A symbol of a gstack's attribute sequence: a material id, or kWildcard for a *-interval.
using Symbol = std::uint32_t;
/// The symbol of a *-interval: it matches nothing, not even another *-interval.
inline constexpr Symbol kWildcard = 0xFFFFFFFFu;
/// Most sequences matched at once (the children of a quadtree node).
inline constexpr std::size_t kMaxSiblings = 4;

/// How a common mapping was found.
enum class MatchMethod : std::uint8_t {
    Trivial = 0,     ///< one sequence, or a sequence without terminals: nothing to search
    Sparse = 1,      ///< longest chain over the tuples of equal symbols (exact)
    Dense = 2,       ///< full dynamic-programming table (exact)
    Progressive = 3, ///< pairwise LCS folded over the sequences (exact for two, a lower bound
                     ///< beyond, used only when both exact methods would exceed their budget)
};

/// A common mapping: the matched terminals, bottom to top, with their position in every
/// sequence. Positions strictly increase from one match to the next in every sequence.
struct CommonMapping {
    /// positions[j][c]: index in sequence c of the j-th matched terminal (c < sequence count).
    std::vector<std::array<std::uint32_t, kMaxSiblings>> positions;
    MatchMethod method = MatchMethod::Trivial; ///< how it was found
    /// Number of matched terminals.
    std::size_t size() const { return positions.size(); }
};

/// The common mapping with the most matched terminals of 1..4 sequences (exact unless the
/// method is Progressive). Symbols equal in every sequence and not kWildcard match.
/// `cellBudget` bounds the dense table and the sparse chain search (cells or tuple pairs)
/// before falling back to Progressive. Throws ValueError for 0 or more than 4 sequences.
CommonMapping matchGstacks(std::span<const std::span<const Symbol>> sequences,
                           std::uint64_t cellBudget = std::uint64_t(1) << 26);

} // namespace strata::quadstack
