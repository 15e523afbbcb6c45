#pragma once
// Private to core: the one prefix sum that turns per-stack interval counts into offsets, shared
// by the parallel builder (per chunk) and StackGridBuilder (verbatim stacks).

#include "strata/core/OffsetArray.hpp"

#include <cstdint>
#include <span>

namespace strata::detail {

/// Write offsets[firstCell + c] for the stacks of `counts`, the first starting at interval
/// `start`; returns the interval one past the last stack.
template <class Count>
std::uint64_t writeOffsets(OffsetArray& offsets, std::uint64_t firstCell,
                           std::span<const Count> counts, std::uint64_t start) {
    for (std::size_t c = 0; c < counts.size(); ++c) {
        offsets.set(firstCell + c, start);
        start += counts[c];
    }
    return start;
}

} // namespace strata::detail
