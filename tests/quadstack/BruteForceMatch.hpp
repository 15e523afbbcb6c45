#pragma once
// Tests only: the thesis's brute-force matchGS (algorithm 1) generalised to k sequences, the
// oracle the dynamic programs are checked against. Exponential without its memo; small inputs.

#include "strata/quadstack/GstackMatching.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

namespace strata::quadstack::test {

/// Most terminals a common mapping of `sequences` (1..4, each at most 7 long) can match: every
/// tuple of positions with one equal terminal symbol is tried as the next match, the rest
/// searched recursively; memoised by the remaining suffixes (the thesis's second heuristic).
inline std::size_t bruteForceMatchCount(std::span<const std::span<const Symbol>> sequences) {
    constexpr std::size_t kMaxLength = 7, kSide = kMaxLength + 1;
    const std::size_t k = sequences.size();
    if (k == 0 || k > kMaxSiblings) throw std::invalid_argument("1 to 4 sequences");
    for (const auto& s : sequences)
        if (s.size() > kMaxLength) throw std::invalid_argument("sequences of at most 7");
    std::vector<int> memo(kSide * kSide * kSide * kSide, -1);
    auto key = [&](const std::array<std::size_t, kMaxSiblings>& from) {
        std::size_t at = 0;
        for (std::size_t c = 0; c < kMaxSiblings; ++c) at = at * kSide + (c < k ? from[c] : 0);
        return at;
    };
    auto best = [&](auto& self, const std::array<std::size_t, kMaxSiblings>& from) -> int {
        int& cached = memo[key(from)];
        if (cached >= 0) return cached;
        int result = 0;
        // Every tuple (p_0 >= from_0, ..., p_k-1 >= from_k-1), odometer style.
        std::array<std::size_t, kMaxSiblings> p = from;
        bool inside = true;
        for (std::size_t c = 0; c < k; ++c) inside = inside && p[c] < sequences[c].size();
        while (inside) {
            const Symbol s = sequences[0][p[0]];
            bool match = s != kWildcard;
            for (std::size_t c = 1; c < k && match; ++c) match = sequences[c][p[c]] == s;
            if (match) {
                std::array<std::size_t, kMaxSiblings> next{};
                for (std::size_t c = 0; c < k; ++c) next[c] = p[c] + 1;
                result = std::max(result, 1 + self(self, next));
            }
            std::size_t c = k;
            while (c-- > 0) {
                if (++p[c] < sequences[c].size()) break;
                p[c] = from[c];
            }
            inside = c != std::size_t(-1);
        }
        return cached = result;
    };
    return std::size_t(best(best, {}));
}

} // namespace strata::quadstack::test
