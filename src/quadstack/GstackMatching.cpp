#include "strata/quadstack/GstackMatching.hpp"

#include "quadstack/GstackMatchingDetail.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

namespace strata::quadstack {
namespace {

using Position = std::uint32_t;
using Tuple = std::array<Position, kMaxSiblings>;

std::uint64_t mulSat(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
        return std::numeric_limits<std::uint64_t>::max();
    return a * b;
}

std::uint64_t addSat(std::uint64_t a, std::uint64_t b) {
    return b > std::numeric_limits<std::uint64_t>::max() - a
               ? std::numeric_limits<std::uint64_t>::max()
               : a + b;
}

/// The sequences restricted to the symbols that occur in all of them (the only ones that can
/// match), renumbered densely, with the original position of every kept entry.
struct Reduced {
    std::size_t k = 0;
    std::uint32_t symbolCount = 0;
    std::array<std::vector<std::uint32_t>, kMaxSiblings> seq;  ///< dense symbol ids
    std::array<std::vector<Position>, kMaxSiblings> origin;    ///< original index of each entry
    std::array<std::vector<std::uint32_t>, kMaxSiblings> count; ///< count[c][id]: occurrences

    bool anyEmpty() const {
        for (std::size_t c = 0; c < k; ++c)
            if (seq[c].empty()) return true;
        return false;
    }
    /// Number of tuples of positions with one equal symbol in every sequence.
    std::uint64_t tupleCount() const {
        std::uint64_t total = 0;
        for (std::uint32_t s = 0; s < symbolCount; ++s) {
            std::uint64_t p = 1;
            for (std::size_t c = 0; c < k; ++c) p = mulSat(p, count[c][s]);
            total = addSat(total, p);
        }
        return total;
    }
    /// Cells of the full dynamic-programming table.
    std::uint64_t tableCells() const {
        std::uint64_t p = 1;
        for (std::size_t c = 0; c < k; ++c) p = mulSat(p, seq[c].size() + 1);
        return p;
    }
    /// A match at reduced positions `p`, in original positions.
    std::array<std::uint32_t, kMaxSiblings> original(const Tuple& p) const {
        std::array<std::uint32_t, kMaxSiblings> out{};
        for (std::size_t c = 0; c < k; ++c) out[c] = origin[c][p[c]];
        return out;
    }
};

Reduced reduce(std::span<const std::span<const Symbol>> sequences) {
    Reduced r;
    r.k = sequences.size();
    // Candidates are the symbols of the first sequence; a bit per sequence that has them.
    std::unordered_map<Symbol, std::uint32_t> candidate;
    std::vector<std::uint8_t> seen;
    for (Symbol s : sequences[0])
        if (s != kWildcard && candidate.emplace(s, std::uint32_t(seen.size())).second)
            seen.push_back(1);
    for (std::size_t c = 1; c < r.k; ++c)
        for (Symbol s : sequences[c])
            if (auto it = candidate.find(s); it != candidate.end())
                seen[it->second] |= std::uint8_t(1u << c);
    const std::uint8_t all = std::uint8_t((1u << r.k) - 1);
    std::vector<std::uint32_t> dense(seen.size(), UINT32_MAX);
    for (std::size_t i = 0; i < seen.size(); ++i)
        if (seen[i] == all) dense[i] = r.symbolCount++;
    for (std::size_t c = 0; c < r.k; ++c) {
        r.count[c].assign(r.symbolCount, 0);
        for (std::size_t i = 0; i < sequences[c].size(); ++i) {
            auto it = candidate.find(sequences[c][i]);
            if (it == candidate.end() || dense[it->second] == UINT32_MAX) continue;
            const std::uint32_t id = dense[it->second];
            r.seq[c].push_back(id);
            r.origin[c].push_back(Position(i));
            ++r.count[c][id];
        }
    }
    return r;
}

/// Longest chain of match tuples in the strict dominance order. Tuples are visited by their
/// first position; each goes one above the highest layer (chains of equal length) that holds
/// a tuple it dominates, found scanning the layers from the top: usually a short scan, T per
/// tuple at worst.
CommonMapping sparse(const Reduced& r) {
    const std::size_t k = r.k;
    std::array<std::vector<std::vector<Position>>, kMaxSiblings> occurrences;
    for (std::size_t c = 1; c < k; ++c) {
        occurrences[c].resize(r.symbolCount);
        for (std::size_t i = 0; i < r.seq[c].size(); ++i)
            occurrences[c][r.seq[c][i]].push_back(Position(i));
    }
    std::vector<Tuple> tuples;
    std::vector<std::uint32_t> groupEnd; // tuples sharing a first position: one group each
    for (std::size_t i0 = 0; i0 < r.seq[0].size(); ++i0) {
        const std::uint32_t s = r.seq[0][i0];
        std::array<std::size_t, kMaxSiblings> at{};
        for (;;) {
            Tuple t{};
            t[0] = Position(i0);
            for (std::size_t c = 1; c < k; ++c) t[c] = occurrences[c][s][at[c]];
            tuples.push_back(t);
            std::size_t c = k - 1;
            while (c >= 1 && ++at[c] == occurrences[c][s].size()) at[c--] = 0;
            if (c == 0) break;
        }
        groupEnd.push_back(std::uint32_t(tuples.size()));
    }
    constexpr std::uint32_t kNone = UINT32_MAX;
    std::vector<std::uint32_t> layerOf(tuples.size(), 0), pred(tuples.size(), kNone);
    std::vector<std::vector<std::uint32_t>> layers;
    std::uint32_t begin = 0;
    for (std::uint32_t end : groupEnd) {
        // A group shares its first position, so no member dominates another: all are placed
        // before any joins a layer.
        for (std::uint32_t t = begin; t < end; ++t) {
            const Tuple& pt = tuples[t];
            for (std::size_t l = layers.size(); l-- > 0 && pred[t] == kNone;) {
                for (std::uint32_t u : layers[l]) {
                    const Tuple& pu = tuples[u];
                    bool below = true;
                    for (std::size_t c = 1; c < k && below; ++c) below = pu[c] < pt[c];
                    if (below) {
                        pred[t] = u;
                        layerOf[t] = std::uint32_t(l + 1);
                        break;
                    }
                }
            }
        }
        for (std::uint32_t t = begin; t < end; ++t) {
            if (layerOf[t] == layers.size()) layers.emplace_back();
            layers[layerOf[t]].push_back(t);
        }
        begin = end;
    }
    CommonMapping out;
    out.method = MatchMethod::Sparse;
    if (layers.empty()) return out;
    for (std::uint32_t t = layers.back().front(); t != kNone; t = pred[t])
        out.positions.push_back(r.original(tuples[t]));
    std::reverse(out.positions.begin(), out.positions.end());
    return out;
}

/// The k-dimensional LCS table, last dimension contiguous; Cell holds the shortest length.
template <typename Cell> CommonMapping denseTable(const Reduced& r) {
    const std::size_t k = r.k;
    std::array<std::size_t, kMaxSiblings> len{}, stride{};
    std::size_t cells = 1;
    for (std::size_t c = k; c-- > 0;) {
        len[c] = r.seq[c].size();
        stride[c] = cells;
        cells *= len[c] + 1;
    }
    std::vector<Cell> table(cells, 0); // the zero faces are the empty prefixes
    const auto& last = r.seq[k - 1];
    std::size_t diagonal = 0;
    for (std::size_t c = 0; c < k; ++c) diagonal += stride[c];
    // Odometer over the outer indices (each from 1), the last dimension in the inner loop.
    std::array<std::size_t, kMaxSiblings> i{};
    for (std::size_t c = 0; c + 1 < k; ++c) i[c] = 1;
    for (;;) {
        std::size_t base = 0;
        for (std::size_t c = 0; c + 1 < k; ++c) base += i[c] * stride[c];
        // The symbol the outer sequences agree on at this cell, if any.
        std::optional<std::uint32_t> common = r.seq[0][i[0] - 1];
        for (std::size_t c = 1; c + 1 < k && common; ++c)
            if (r.seq[c][i[c] - 1] != *common) common.reset();
        const std::uint32_t want = common ? *common : UINT32_MAX; // never a dense id
        for (std::size_t j = 1; j <= len[k - 1]; ++j) {
            const std::size_t at = base + j;
            Cell v;
            if (last[j - 1] == want) {
                v = Cell(table[at - diagonal] + 1);
            } else {
                v = table[at - 1];
                for (std::size_t c = 0; c + 1 < k; ++c) v = std::max(v, table[at - stride[c]]);
            }
            table[at] = v;
        }
        std::size_t c = k - 1;
        while (c-- > 0) {
            if (++i[c] <= len[c]) break;
            i[c] = 1;
        }
        if (c == std::size_t(-1)) break;
    }
    CommonMapping out;
    out.method = MatchMethod::Dense;
    Tuple p{};
    for (std::size_t c = 0; c < k; ++c) p[c] = Position(len[c]);
    auto index = [&] {
        std::size_t at = 0;
        for (std::size_t c = 0; c < k; ++c) at += p[c] * stride[c];
        return at;
    };
    for (;;) {
        bool atFace = false;
        for (std::size_t c = 0; c < k; ++c) atFace = atFace || p[c] == 0;
        if (atFace) break;
        bool equal = true;
        for (std::size_t c = 1; c < k && equal; ++c)
            equal = r.seq[c][p[c] - 1] == r.seq[0][p[0] - 1];
        if (equal) {
            // Taking a common last symbol is always optimal, as in the two-sequence LCS.
            for (std::size_t c = 0; c < k; ++c) --p[c];
            out.positions.push_back(r.original(p));
            continue;
        }
        const std::size_t at = index();
        std::size_t c = 0;
        while (table[at - stride[c]] != table[at]) ++c; // some neighbour carries the value
        --p[c];
    }
    std::reverse(out.positions.begin(), out.positions.end());
    return out;
}

/// The table with the narrowest cell that holds the longest possible match.
CommonMapping dense(const Reduced& r) {
    std::size_t shortest = r.seq[0].size();
    for (std::size_t c = 1; c < r.k; ++c) shortest = std::min(shortest, r.seq[c].size());
    if (shortest <= std::numeric_limits<std::uint8_t>::max()) return denseTable<std::uint8_t>(r);
    if (shortest <= std::numeric_limits<std::uint16_t>::max())
        return denseTable<std::uint16_t>(r);
    return denseTable<std::uint32_t>(r);
}

/// One matched entry of the progressive fold: its symbol and its positions so far.
struct Entry {
    std::uint32_t symbol;
    Tuple p;
};

/// Two-sequence LCS of the entries so far with sequence c; the kept entries gain position c.
template <typename Cell>
std::vector<Entry> foldPair(const std::vector<Entry>& a, const std::vector<std::uint32_t>& b,
                            std::size_t c) {
    const std::size_t n = a.size(), m = b.size(), w = m + 1;
    std::vector<Cell> table((n + 1) * w, 0);
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j)
            table[i * w + j] = a[i - 1].symbol == b[j - 1]
                                   ? Cell(table[(i - 1) * w + j - 1] + 1)
                                   : std::max(table[(i - 1) * w + j], table[i * w + j - 1]);
    std::vector<Entry> out;
    for (std::size_t i = n, j = m; i > 0 && j > 0;) {
        if (a[i - 1].symbol == b[j - 1]) {
            Entry e = a[--i];
            e.p[c] = Position(--j);
            out.push_back(e);
        } else if (table[(i - 1) * w + j] >= table[i * w + j - 1]) {
            --i;
        } else {
            --j;
        }
    }
    std::reverse(out.begin(), out.end());
    return out;
}

/// Sequence 0 folded with 1, the result with 2, and so on: each step exact, the whole only a
/// lower bound, since an optimal pair may keep the wrong symbols for the next sequence.
CommonMapping progressive(const Reduced& r) {
    std::vector<Entry> chain;
    chain.reserve(r.seq[0].size());
    for (std::size_t i = 0; i < r.seq[0].size(); ++i) chain.push_back({r.seq[0][i], {Position(i)}});
    for (std::size_t c = 1; c < r.k && !chain.empty(); ++c)
        chain = std::min(chain.size(), r.seq[c].size()) <= std::numeric_limits<std::uint16_t>::max()
                    ? foldPair<std::uint16_t>(chain, r.seq[c], c)
                    : foldPair<std::uint32_t>(chain, r.seq[c], c);
    CommonMapping out;
    out.method = MatchMethod::Progressive;
    for (const Entry& e : chain) out.positions.push_back(r.original(e.p));
    return out;
}

/// Refuses what no mapping can be computed for, in the words of matchGstacks's contract.
void checkCount(std::span<const std::span<const Symbol>> sequences) {
    if (sequences.empty() || sequences.size() > kMaxSiblings)
        throw ValueError("gstack matching takes 1 to " + std::to_string(kMaxSiblings) +
                         " sequences, not " + std::to_string(sequences.size()));
    for (const auto& s : sequences)
        if (s.size() > std::numeric_limits<Position>::max())
            throw ValueError("a gstack attribute sequence of " + std::to_string(s.size()) +
                             " intervals is longer than the 2^32 - 1 a match position holds");
}

/// The answer when there is nothing to search (one sequence, or a sequence without a symbol
/// shared by all), or nothing if there is a search to do.
std::optional<CommonMapping> trivial(std::span<const std::span<const Symbol>> sequences,
                                     const Reduced& r) {
    CommonMapping out;
    out.method = MatchMethod::Trivial;
    if (sequences.size() == 1) {
        for (std::size_t i = 0; i < sequences[0].size(); ++i)
            if (sequences[0][i] != kWildcard) out.positions.push_back({std::uint32_t(i)});
        return out;
    }
    if (r.anyEmpty()) return out;
    return std::nullopt;
}

} // namespace

/// The common case of geological stacks: short sequences in which no material repeats. Each
/// symbol of the first sequence found once in every other is one tuple; the longest chain
/// of tuples, in the first sequence's order, is an O(m^2) search on the stack, without the
/// allocations of the general path. Nothing if a sequence is long or repeats a symbol.
std::optional<CommonMapping> distinctSymbols(std::span<const std::span<const Symbol>> sequences) {
    constexpr std::size_t kMax = 64;
    const std::size_t k = sequences.size();
    if (k < 2) return std::nullopt;
    for (const auto& s : sequences)
        if (s.size() > kMax) return std::nullopt;
    std::array<Tuple, kMax> tuples;
    std::size_t count = 0;
    for (std::size_t c = 0; c < k; ++c)
        for (std::size_t i = 0; i < sequences[c].size(); ++i)
            for (std::size_t j = i + 1; j < sequences[c].size(); ++j)
                if (sequences[c][i] == sequences[c][j] && sequences[c][i] != kWildcard)
                    return std::nullopt;
    for (std::size_t i = 0; i < sequences[0].size(); ++i) {
        const Symbol s = sequences[0][i];
        if (s == kWildcard) continue;
        Tuple t{};
        t[0] = Position(i);
        bool everywhere = true;
        for (std::size_t c = 1; c < k && everywhere; ++c) {
            const auto& q = sequences[c];
            const auto it = std::find(q.begin(), q.end(), s);
            everywhere = it != q.end();
            if (everywhere) t[c] = Position(it - q.begin());
        }
        if (everywhere) tuples[count++] = t;
    }
    if (count == 0) return std::nullopt; // the general path reports it as Trivial
    std::array<std::uint8_t, kMax> length{};
    std::array<std::int8_t, kMax> pred{};
    std::size_t best = kMax;
    for (std::size_t t = 0; t < count; ++t) {
        length[t] = 1;
        pred[t] = -1;
        for (std::size_t u = 0; u < t; ++u) {
            bool below = true;
            for (std::size_t c = 1; c < k && below; ++c) below = tuples[u][c] < tuples[t][c];
            if (below && length[u] + 1 > length[t]) length[t] = std::uint8_t(length[u] + 1),
                                                    pred[t] = std::int8_t(u);
        }
        if (best == kMax || length[t] > length[best]) best = t;
    }
    CommonMapping m;
    m.method = MatchMethod::Sparse;
    for (auto t = best == kMax ? -1 : std::int64_t(best); t >= 0; t = pred[std::size_t(t)])
        m.positions.push_back(tuples[std::size_t(t)]);
    std::reverse(m.positions.begin(), m.positions.end());
    return m;
}

/// Bounds of the allocation-free path: sequences of a geological stack (a material may
/// repeat, as the bottom and top formation of a fold) and the tuples they make.
constexpr std::size_t kSmallLength = 64;
constexpr std::size_t kSmallTuples = 1024;

/// reduce() for sequences of at most kSmallLength, in fixed arrays: the same kept entries,
/// dense ids in the order of their first occurrence in sequence 0.
struct SmallReduced {
    std::size_t k = 0;
    std::uint32_t symbolCount = 0;
    std::array<std::uint8_t, kMaxSiblings> len{};
    std::array<std::array<std::uint8_t, kSmallLength>, kMaxSiblings> seq{};
    std::array<std::array<std::uint8_t, kSmallLength>, kMaxSiblings> origin{};
    std::array<std::array<std::uint8_t, kSmallLength>, kMaxSiblings> count{};
};

bool reduceSmall(std::span<const std::span<const Symbol>> sequences, SmallReduced& r) {
    r.k = sequences.size();
    for (const auto& q : sequences)
        if (q.size() > kSmallLength) return false;
    std::array<Symbol, kSmallLength> candidate;
    std::array<std::uint8_t, kSmallLength> seen{};
    std::size_t candidates = 0;
    const auto find = [&](Symbol s) {
        std::size_t i = 0;
        while (i < candidates && candidate[i] != s) ++i;
        return i; // candidates: not a candidate
    };
    for (Symbol s : sequences[0])
        if (s != kWildcard && find(s) == candidates) seen[candidates] = 1, candidate[candidates++] = s;
    for (std::size_t c = 1; c < r.k; ++c)
        for (Symbol s : sequences[c])
            if (s != kWildcard)
                if (const auto i = find(s); i < candidates) seen[i] |= std::uint8_t(1u << c);
    const std::uint8_t all = std::uint8_t((1u << r.k) - 1);
    std::array<std::uint8_t, kSmallLength> dense;
    for (std::size_t i = 0; i < candidates; ++i)
        dense[i] = seen[i] == all ? std::uint8_t(r.symbolCount++) : std::uint8_t(0xFF);
    for (std::size_t c = 0; c < r.k; ++c)
        for (std::size_t i = 0; i < sequences[c].size(); ++i) {
            const Symbol s = sequences[c][i];
            const std::size_t at = s == kWildcard ? candidates : find(s);
            if (at == candidates || dense[at] == 0xFF) continue;
            r.seq[c][r.len[c]] = dense[at];
            r.origin[c][r.len[c]++] = std::uint8_t(i);
            ++r.count[c][dense[at]];
        }
    return true;
}

/// Positions 1..3 of a short tuple, a byte each (position 0 orders the scan, it is not
/// compared): one subtraction tests the dominance of all three.
using Packed = std::uint32_t;
constexpr Packed kHighBits = 0x80808080u;

/// True if every position of `u` is below that of `t` (positions < 128, unused bytes 0 in
/// both; `ones` has 1 in the bytes in use). Each byte of (t | 0x80) - (u + 1) keeps its high
/// bit exactly when t >= u + 1, and no byte borrows from the next.
inline bool dominates(Packed t, Packed u, Packed ones) {
    return (((t | kHighBits) - (u + ones)) & kHighBits) == kHighBits;
}

/// Byte-wise minimum.
inline Packed minBytes(Packed a, Packed b) {
    Packed out = 0;
    for (unsigned s = 0; s < 32; s += 8) out |= std::min((a >> s) & 0xFFu, (b >> s) & 0xFFu) << s;
    return out;
}

/// sparse() on a SmallReduced: the same tuples in the same order, the same layer scan, so
/// the same chain; layers are linked lists in insertion order instead of vectors, and a
/// layer whose byte-wise minimum the tuple does not dominate holds nothing it dominates, so
/// the scan skips it without visiting its members.
CommonMapping sparseSmall(const SmallReduced& r) {
    const std::size_t k = r.k;
    // occurrences[c] of each symbol: positions grouped by symbol, ascending.
    std::array<std::array<std::uint8_t, kSmallLength + 1>, kMaxSiblings> first{};
    std::array<std::array<std::uint8_t, kSmallLength>, kMaxSiblings> occ{};
    for (std::size_t c = 1; c < k; ++c) {
        for (std::uint32_t s = 0; s < r.symbolCount; ++s)
            first[c][s + 1] = std::uint8_t(first[c][s] + r.count[c][s]);
        std::array<std::uint8_t, kSmallLength> fill{};
        for (std::size_t i = 0; i < r.len[c]; ++i) {
            const auto s = r.seq[c][i];
            occ[c][first[c][s] + fill[s]++] = std::uint8_t(i);
        }
    }
    Packed ones = 0;
    for (std::size_t c = 1; c < k; ++c) ones |= Packed(1) << (8 * (c - 1));
    constexpr std::uint16_t kNone = 0xFFFF;
    std::array<std::uint8_t, kSmallTuples> firstPos;
    std::array<Packed, kSmallTuples> packed;
    std::array<std::uint16_t, kSmallTuples> pred, layerOf, next;
    std::array<std::uint16_t, kSmallTuples> head, tail; // per layer
    std::array<Packed, kSmallTuples> layerMin;
    std::size_t layers = 0, n = 0;
    for (std::size_t i0 = 0; i0 < r.len[0]; ++i0) {
        const std::uint8_t s = r.seq[0][i0];
        const std::size_t begin = n;
        std::array<std::size_t, kMaxSiblings> at{};
        for (;;) {
            Packed t = 0;
            for (std::size_t c = 1; c < k; ++c)
                t |= Packed(occ[c][first[c][s] + at[c]]) << (8 * (c - 1));
            firstPos[n] = std::uint8_t(i0);
            packed[n++] = t;
            std::size_t c = k - 1;
            while (c >= 1 && ++at[c] == r.count[c][s]) at[c--] = 0;
            if (c == 0) break;
        }
        // A group shares its first position: all are placed before any joins a layer.
        for (std::size_t t = begin; t < n; ++t) {
            const Packed pt = packed[t];
            pred[t] = kNone, layerOf[t] = 0;
            for (std::size_t l = layers; l-- > 0 && pred[t] == kNone;) {
                if (!dominates(pt, layerMin[l], ones)) continue;
                for (std::uint16_t u = head[l]; u != kNone; u = next[u])
                    if (dominates(pt, packed[u], ones)) {
                        pred[t] = u, layerOf[t] = std::uint16_t(l + 1);
                        break;
                    }
            }
        }
        for (std::size_t t = begin; t < n; ++t) {
            const std::size_t l = layerOf[t];
            next[t] = kNone;
            if (l == layers) {
                head[layers++] = std::uint16_t(t);
                layerMin[l] = packed[t];
            } else {
                next[tail[l]] = std::uint16_t(t);
                layerMin[l] = minBytes(layerMin[l], packed[t]);
            }
            tail[l] = std::uint16_t(t);
        }
    }
    CommonMapping out;
    out.method = MatchMethod::Sparse;
    if (layers == 0) return out;
    std::size_t length = 0;
    for (std::uint16_t t = head[layers - 1]; t != kNone; t = pred[t]) ++length;
    out.positions.resize(length);
    for (std::uint16_t t = head[layers - 1]; t != kNone; t = pred[t]) {
        auto& p = out.positions[--length];
        p[0] = r.origin[0][firstPos[t]];
        for (std::size_t c = 1; c < k; ++c) p[c] = r.origin[c][(packed[t] >> (8 * (c - 1))) & 0xFFu];
    }
    return out;
}

/// matchGstacks for short sequences whose choice is the sparse search over few tuples,
/// without allocations (the general path allocates some thirty vectors per call); nothing
/// otherwise. Same answer as the general path, method included.
std::optional<CommonMapping> smallSparse(std::span<const std::span<const Symbol>> sequences,
                                         std::uint64_t cellBudget) {
    if (sequences.size() < 2) return std::nullopt;
    SmallReduced r;
    if (!reduceSmall(sequences, r)) return std::nullopt;
    std::uint64_t tuples = 0, cells = 1;
    for (std::uint32_t s = 0; s < r.symbolCount; ++s) {
        std::uint64_t p = 1;
        for (std::size_t c = 0; c < r.k; ++c) p *= r.count[c][s];
        tuples += p; // at most 64^4 per symbol: no overflow
    }
    for (std::size_t c = 0; c < r.k; ++c) {
        if (r.len[c] == 0) return CommonMapping{}; // trivial(): a sequence without terminals
        cells *= r.len[c] + 1u;
    }
    if (tuples > kSmallTuples) return std::nullopt;
    // The choice of matchGstacks, on the same counts.
    const std::uint64_t pairs = tuples * tuples;
    const bool sparseFits = pairs <= cellBudget, denseFits = cells <= cellBudget;
    if (!(sparseFits && (!denseFits || pairs / 8 <= cells))) return std::nullopt;
    return sparseSmall(r);
}

CommonMapping matchGstacks(std::span<const std::span<const Symbol>> sequences,
                           std::uint64_t cellBudget) {
    checkCount(sequences);
    // Its chain search compares at most 64^2 pairs, within any budget that large.
    if (cellBudget >= 64 * 64)
        if (auto m = distinctSymbols(sequences)) return *m;
    if (auto m = smallSparse(sequences, cellBudget)) return *m;
    const Reduced r = reduce(sequences);
    if (auto t = trivial(sequences, r)) return *t;
    // Sparse compares up to T^2 / 2 pairs, dense visits every cell once: the cheaper of the
    // two that fits the budget (for distinct materials T is about the stack length). The
    // layer scan mostly stops early (4 random sequences of 40 and 50 over 10 symbols: 3 and
    // 11 ms, the table 10 and 30 ms), so sparse is taken up to T^2 / 8 = cells.
    const std::uint64_t pairs = mulSat(r.tupleCount(), r.tupleCount());
    const std::uint64_t cells = r.tableCells();
    const bool sparseFits = pairs <= cellBudget, denseFits = cells <= cellBudget;
    if (sparseFits && (!denseFits || pairs / 8 <= cells)) return sparse(r);
    if (denseFits) return dense(r);
    return progressive(r);
}

namespace detail {

CommonMapping matchGstacksWith(std::span<const std::span<const Symbol>> sequences,
                               MatchMethod method) {
    checkCount(sequences);
    const Reduced r = reduce(sequences);
    if (auto t = trivial(sequences, r)) return *t;
    switch (method) {
    case MatchMethod::Sparse: return sparse(r);
    case MatchMethod::Dense: return dense(r);
    case MatchMethod::Progressive: return progressive(r);
    case MatchMethod::Trivial: break;
    }
    throw ValueError("a gstack matching method to force must be Sparse, Dense or Progressive");
}

} // namespace detail
} // namespace strata::quadstack
