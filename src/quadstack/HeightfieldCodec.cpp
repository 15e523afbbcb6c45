#include "strata/quadstack/HeightfieldCodec.hpp"

#include "quadstack/Rounding.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <string>

namespace strata::quadstack {

namespace {

constexpr std::uint32_t kHeaderWords = 5;
constexpr std::uint32_t kDescriptorWords = 2;
constexpr std::uint32_t kMaxBlock = 64;
constexpr std::uint32_t kOffsetBits = 26;
constexpr std::uint32_t kOffsetMask = (1u << kOffsetBits) - 1u;
constexpr std::uint64_t kMaxDataWords = std::uint64_t(1) << kOffsetBits;

/// The bits of v (< 2^32) moved to the even bit positions.
inline std::uint64_t spreadBits(std::uint64_t v) {
    v = (v | v << 16) & 0x0000FFFF0000FFFFull;
    v = (v | v << 8) & 0x00FF00FF00FF00FFull;
    v = (v | v << 4) & 0x0F0F0F0F0F0F0F0Full;
    v = (v | v << 2) & 0x3333333333333333ull;
    return (v | v << 1) & 0x5555555555555555ull;
}

/// Rank of (x, y) in the Morton (Z) order of the valid cells of an nx x ny grid (x, y inside
/// it): from the top level down, add the cells of the quadrants that precede (x, y)'s. The
/// quadrants are clipped to the grid, so the ranks are 0 .. nx * ny - 1 with no gaps.
inline std::uint64_t mortonRank(std::uint64_t nx, std::uint64_t ny, std::uint64_t x,
                                std::uint64_t y) {
    const std::uint64_t side = std::max(nx, ny);
    int level = side > 1 ? static_cast<int>(std::bit_width(side - 1)) : 0;
    std::uint64_t rank = 0, ox = 0, oy = 0;
    while (level-- > 0) {
        const std::uint64_t s = std::uint64_t(1) << level;
        // A square wholly inside the grid has no clipped quadrants below it: the plain
        // interleave of the remaining bits is the rank inside it (most queries stop here).
        if (nx - ox >= 2 * s && ny - oy >= 2 * s)
            return rank + (spreadBits(x & (2 * s - 1)) | spreadBits(y & (2 * s - 1)) << 1);
        // (ox, oy) is inside the grid (it is the corner of a quadrant holding (x, y)), so the
        // left column and the bottom row are never empty; the others may be.
        const std::uint64_t wl = std::min(s, nx - ox), hb = std::min(s, ny - oy);
        const std::uint64_t wr = nx > ox + s ? std::min(s, nx - ox - s) : 0;
        const bool right = (x >> level) & 1u, top = (y >> level) & 1u;
        if (top) {
            rank += (wl + wr) * hb;
            oy += s;
        }
        if (right) {
            rank += wl * (top ? std::min(s, ny - oy) : hb);
            ox += s;
        }
    }
    return rank;
}

/// The integer n of a height in FloatBits mode: the float's bits mapped so that the integer
/// order is the float order (negative floats flipped under the positive ones).
inline std::uint32_t floatToOrdered(float h) {
    const auto u = std::bit_cast<std::uint32_t>(h);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

/// Inverse of floatToOrdered.
inline float orderedToFloat(std::uint32_t n) {
    return std::bit_cast<float>((n & 0x80000000u) ? (n & 0x7FFFFFFFu) : ~n);
}

/// The height of integer n (n wraps mod 2^64: a corrupt file yields a wrong height, not UB).
inline float heightOf(std::uint64_t n, HeightMode mode, double step) {
    return mode == HeightMode::Grid ? float(double(static_cast<std::int64_t>(n)) * step)
                                    : orderedToFloat(static_cast<std::uint32_t>(n));
}

/// Delta number `rank` of `width` bits packed LSB-first from `data` (width 1..32): one word
/// read, two if the delta straddles a word boundary.
inline std::uint32_t readDelta(const std::uint32_t* data, std::uint64_t rank, std::uint32_t width) {
    const std::uint64_t bit = rank * width;
    const std::uint64_t word = bit >> 5;
    const std::uint32_t shift = std::uint32_t(bit & 31u);
    std::uint64_t v = data[word];
    if (shift + width > 32)
        v |= std::uint64_t(data[word + 1]) << 32;
    return std::uint32_t((v >> shift) & ((std::uint64_t(1) << width) - 1u));
}

/// Words of `count` deltas of `width` bits.
inline std::uint64_t dataWordsOf(std::uint64_t count, std::uint32_t width) {
    return (count * width + 31u) / 32u;
}

/// ceil(n / b) for n > 0 (n + b - 1 could wrap for n near 2^32).
inline std::uint32_t ceilDiv(std::uint32_t n, std::uint32_t b) { return (n - 1) / b + 1; }

/// The block layout of one heightfield: block grid size and the Morton order of the values
/// inside each of the (at most four) block shapes.
struct Layout {
    std::uint32_t w, h, b, nbx, nby;
    /// Per shape (bit 0: clipped in x, bit 1: clipped in y), local ly * kMaxBlock + lx by rank.
    std::array<std::vector<std::uint16_t>, 4> order;

    Layout(std::uint32_t width, std::uint32_t height, std::uint32_t block)
        : w(width), h(height), b(block), nbx(ceilDiv(width, block)), nby(ceilDiv(height, block)) {
        // Only the shapes some block has: most heightfields are smaller than one block, and
        // the full shape's order would cost b * b ranks for nothing.
        const bool fullX = w / b > 0, clippedX = w % b != 0;
        const bool fullY = h / b > 0, clippedY = h % b != 0;
        for (std::uint32_t s = 0; s < 4; ++s) {
            if (!((s & 1u) ? clippedX : fullX) || !((s & 2u) ? clippedY : fullY)) continue;
            const std::uint32_t bw = (s & 1u) ? w - (nbx - 1) * b : b;
            const std::uint32_t bh = (s & 2u) ? h - (nby - 1) * b : b;
            auto& o = order[s];
            o.resize(std::size_t(bw) * bh);
            for (std::uint32_t ly = 0; ly < bh; ++ly)
                for (std::uint32_t lx = 0; lx < bw; ++lx)
                    o[mortonRank(bw, bh, lx, ly)] = std::uint16_t(ly * kMaxBlock + lx);
        }
    }
    std::uint64_t blocks() const { return std::uint64_t(nbx) * nby; }
    std::uint32_t blockWidth(std::uint32_t bx) const { return std::min(b, w - bx * b); }
    std::uint32_t blockHeight(std::uint32_t by) const { return std::min(b, h - by * b); }
    /// The value order of block (bx, by).
    const std::vector<std::uint16_t>& orderOf(std::uint32_t bx, std::uint32_t by) const {
        return order[(blockWidth(bx) != b ? 1u : 0u) | (blockHeight(by) != b ? 2u : 0u)];
    }
};

/// Grid-mode integers of `heights`, or nothing if one height is off the grid (bitwise: -0.0
/// and heights whose nearest multiple rounds to another float are off it) or the range
/// exceeds 32 bits. `lo` gets the smallest.
bool gridIntegers(std::span<const float> heights, double step, std::int64_t* n,
                  std::int64_t& lo) {
    if (!(step > 0.0))
        return false;
    std::int64_t hi = INT64_MIN;
    lo = INT64_MAX;
    for (std::size_t i = 0; i < heights.size(); ++i) {
        const double q = double(heights[i]) / step;
        if (!(std::fabs(q) < 0x1p62))
            return false; // llround would overflow
        const std::int64_t k = roundHalfAway(q);
        if (std::bit_cast<std::uint32_t>(float(double(k) * step)) !=
            std::bit_cast<std::uint32_t>(heights[i]))
            return false;
        n[i] = k;
        lo = std::min(lo, k);
        hi = std::max(hi, k);
    }
    return std::uint64_t(hi - lo) <= UINT32_MAX;
}

std::string hfName(std::size_t id) { return "heightfield " + std::to_string(id) + ": "; }

} // namespace

HeightfieldPool::HeightfieldPool(double stepM, std::uint32_t blockSize)
    : m_step(stepM), m_block(blockSize) {
    if (!std::isfinite(stepM) || stepM < 0.0)
        throw ValueError("heightfield pool: vertical step must be finite and >= 0 m, got " +
                         std::to_string(stepM) + " m");
    if (blockSize < 1 || blockSize > kMaxBlock)
        throw ValueError("heightfield pool: block size must be in 1 .. 64 values, got " +
                         std::to_string(blockSize));
}

std::uint32_t HeightfieldPool::add(std::uint32_t width, std::uint32_t height,
                                   std::span<const float> heights) {
    return append(encode(width, height, heights));
}

std::uint32_t HeightfieldPool::append(std::span<const std::uint32_t> encoded) {
    if (m_index.size() >= UINT32_MAX) throw ValueError("heightfield pool: too many heightfields");
    m_index.push_back(m_words.size());
    m_words.insert(m_words.end(), encoded.begin(), encoded.end());
    return std::uint32_t(m_index.size() - 1);
}

std::vector<std::uint32_t> HeightfieldPool::encode(std::uint32_t width, std::uint32_t height,
                                                   std::span<const float> heights) const {
    const std::size_t id = m_index.size(); // the id add() would give, for messages
    if (width == 0 || height == 0 || std::uint64_t(width) * height != heights.size())
        throw ValueError(hfName(id) + "size " + std::to_string(width) + " x " +
                         std::to_string(height) + " does not match " +
                         std::to_string(heights.size()) + " heights (and must not be 0)");
    for (std::size_t i = 0; i < heights.size(); ++i)
        if (!std::isfinite(heights[i]))
            throw ValueError(hfName(id) + "height at (" + std::to_string(i % width) + ", " +
                             std::to_string(i / width) + ") is not finite");

    // Scratch per thread: many threads encode for one pool, one heightfield after another.
    thread_local std::vector<std::int64_t> n;
    thread_local std::optional<Layout> cached;
    thread_local std::vector<std::uint64_t> blockAt; // row-major block numbers by rank
    thread_local std::vector<std::int64_t> blockLo;
    thread_local std::vector<std::uint32_t> blockBits;
    n.resize(heights.size());
    HeightMode mode = HeightMode::Grid;
    std::int64_t hfMin = 0;
    if (!gridIntegers(heights, m_step, n.data(), hfMin)) {
        mode = HeightMode::FloatBits;
        for (std::size_t i = 0; i < heights.size(); ++i)
            n[i] = floatToOrdered(heights[i]);
        hfMin = *std::min_element(n.begin(), n.end());
    }

    // The heightfields of one node come one after the other, all of one size.
    if (!cached || cached->w != width || cached->h != height || cached->b != m_block)
        cached.emplace(width, height, m_block);
    const Layout& lay = *cached;
    blockAt.resize(lay.blocks());
    for (std::uint32_t by = 0; by < lay.nby; ++by)
        for (std::uint32_t bx = 0; bx < lay.nbx; ++bx)
            blockAt[mortonRank(lay.nbx, lay.nby, bx, by)] = std::uint64_t(by) * lay.nbx + bx;

    // First each block's base and bit width, so that the words are allocated once.
    blockLo.resize(blockAt.size());
    blockBits.resize(blockAt.size());
    std::uint64_t dataWords = 0;
    for (std::uint64_t r = 0; r < blockAt.size(); ++r) {
        const auto bx = std::uint32_t(blockAt[r] % lay.nbx),
                   by = std::uint32_t(blockAt[r] / lay.nbx);
        const auto& order = lay.orderOf(bx, by);
        const std::int64_t* origin = n.data() + (std::uint64_t(by) * m_block * width +
                                                 std::uint64_t(bx) * m_block);
        std::int64_t lo = INT64_MAX, hi = INT64_MIN;
        for (auto local : order) {
            const std::int64_t v = origin[(local / kMaxBlock) * std::uint64_t(width) + local % kMaxBlock];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        blockLo[r] = lo;
        blockBits[r] = std::uint32_t(std::bit_width(std::uint64_t(hi - lo)));
        if (blockBits[r]) dataWords += dataWordsOf(order.size(), blockBits[r]);
    }
    if (dataWords > kMaxDataWords)
        throw ValueError(hfName(id) + "packed data exceed 2^26 words; use smaller heightfields");

    // Build in a local buffer: a throw leaves the pool as it was.
    const std::uint64_t dataStart = kHeaderWords + kDescriptorWords * lay.blocks();
    std::vector<std::uint32_t> out(dataStart + dataWords);
    out[0] = width;
    out[1] = height;
    out[2] = static_cast<std::uint32_t>(mode);
    out[3] = std::uint32_t(std::uint64_t(hfMin));
    out[4] = std::uint32_t(std::uint64_t(hfMin) >> 32);
    std::uint32_t* data = out.data() + dataStart;
    std::uint64_t offset = 0;
    for (std::uint64_t r = 0; r < blockAt.size(); ++r) {
        const std::uint32_t bits = blockBits[r];
        const std::int64_t lo = blockLo[r];
        std::uint32_t* desc = out.data() + kHeaderWords + kDescriptorWords * r;
        desc[0] = std::uint32_t(lo - hfMin);
        // A block without data words points at 0: only blocks with data need the 26 bits.
        desc[1] = (bits << kOffsetBits) | (bits ? std::uint32_t(offset) : 0u);
        if (bits == 0)
            continue;
        const auto bx = std::uint32_t(blockAt[r] % lay.nbx),
                   by = std::uint32_t(blockAt[r] / lay.nbx);
        const auto& order = lay.orderOf(bx, by);
        const std::int64_t* origin = n.data() + (std::uint64_t(by) * m_block * width +
                                                 std::uint64_t(bx) * m_block);
        std::uint64_t acc = 0;
        std::uint32_t have = 0;
        std::uint32_t* p = data + offset;
        for (auto local : order) {
            const std::int64_t v = origin[(local / kMaxBlock) * std::uint64_t(width) + local % kMaxBlock];
            acc |= std::uint64_t(v - lo) << have;
            have += bits;
            if (have >= 32) {
                *p++ = std::uint32_t(acc);
                acc >>= 32;
                have -= 32;
            }
        }
        if (have > 0)
            *p++ = std::uint32_t(acc);
        offset += dataWordsOf(order.size(), bits);
    }
    // A thread keeps small scratch for the next heightfield, not the root's of a large model.
    if (n.capacity() > (std::size_t(1) << 18)) std::vector<std::int64_t>().swap(n);
    return out;
}

std::vector<std::uint32_t> HeightfieldPool::rowMajorDescriptorWords() const {
    std::vector<std::uint32_t> out(m_words);
    for (const std::uint64_t at : m_index) {
        const std::uint32_t* hf = m_words.data() + at;
        const std::uint32_t nbx = ceilDiv(hf[0], m_block), nby = ceilDiv(hf[1], m_block);
        const std::uint32_t* from = hf + kHeaderWords;
        std::uint32_t* to = out.data() + at + kHeaderWords;
        for (std::uint32_t by = 0; by < nby; ++by)
            for (std::uint32_t bx = 0; bx < nbx; ++bx) {
                const std::uint64_t r = mortonRank(nbx, nby, bx, by);
                const std::uint64_t k = std::uint64_t(by) * nbx + bx;
                to[kDescriptorWords * k] = from[kDescriptorWords * r];
                to[kDescriptorWords * k + 1] = from[kDescriptorWords * r + 1];
            }
    }
    return out;
}

float HeightfieldPool::at(std::uint32_t id, std::uint32_t x, std::uint32_t y) const {
    const std::uint32_t* hf = m_words.data() + m_index[id];
    const std::uint32_t w = hf[0], h = hf[1], b = m_block;
    const std::uint32_t bx = x / b, by = y / b, lx = x - bx * b, ly = y - by * b;
    const std::uint32_t nbx = ceilDiv(w, b), nby = ceilDiv(h, b);
    const std::uint32_t* desc = hf + kHeaderWords + kDescriptorWords * mortonRank(nbx, nby, bx, by);
    const std::uint32_t bits = desc[1] >> kOffsetBits;
    std::uint64_t n = (std::uint64_t(hf[4]) << 32 | hf[3]) + desc[0];
    if (bits) {
        const std::uint32_t* data = hf + kHeaderWords +
                                    kDescriptorWords * std::uint64_t(nbx) * nby +
                                    (desc[1] & kOffsetMask);
        const std::uint32_t bw = std::min(b, w - bx * b), bh = std::min(b, h - by * b);
        n += readDelta(data, mortonRank(bw, bh, lx, ly), bits);
    }
    return heightOf(n, static_cast<HeightMode>(hf[2] & 0xFFu), m_step);
}

template <class Visit>
void HeightfieldPool::forEachValue(std::uint32_t id, std::size_t outSize, Visit&& visit) const {
    const std::uint32_t* hf = m_words.data() + m_index[id];
    const std::uint32_t w = hf[0], h = hf[1];
    if (outSize != std::uint64_t(w) * h)
        throw ValueError(hfName(id) + "decode into " + std::to_string(outSize) +
                         " values; the heightfield has " + std::to_string(std::uint64_t(w) * h));
    const std::uint64_t hfMin = std::uint64_t(hf[4]) << 32 | hf[3];
    const Layout lay(w, h, m_block);
    const std::uint32_t* data = hf + kHeaderWords + kDescriptorWords * lay.blocks();
    for (std::uint32_t by = 0; by < lay.nby; ++by)
        for (std::uint32_t bx = 0; bx < lay.nbx; ++bx) {
            const std::uint32_t* desc =
                hf + kHeaderWords + kDescriptorWords * mortonRank(lay.nbx, lay.nby, bx, by);
            const std::uint32_t bits = desc[1] >> kOffsetBits;
            const std::uint64_t base = hfMin + desc[0];
            const std::uint64_t origin = (std::uint64_t(by) * m_block) * w + std::uint64_t(bx) * m_block;
            const auto& order = lay.orderOf(bx, by);
            const auto at = [&](std::uint16_t local) {
                return origin + (local / kMaxBlock) * std::uint64_t(w) + local % kMaxBlock;
            };
            if (bits == 0) {
                for (auto local : order) visit(at(local), base);
                continue;
            }
            // Sequential unpacking: each data word is read once.
            const std::uint32_t* p = data + (desc[1] & kOffsetMask);
            const std::uint64_t mask = (std::uint64_t(1) << bits) - 1u;
            std::uint64_t acc = 0;
            std::uint32_t have = 0;
            for (auto local : order) {
                if (have < bits) {
                    acc |= std::uint64_t(*p++) << have;
                    have += 32;
                }
                visit(at(local), base + (acc & mask));
                acc >>= bits;
                have -= bits;
            }
        }
}

void HeightfieldPool::decode(std::uint32_t id, std::span<float> out) const {
    const HeightMode m = mode(id);
    forEachValue(id, out.size(), [&](std::uint64_t i, std::uint64_t n) {
        out[i] = heightOf(n, m, m_step);
    });
}

void HeightfieldPool::integers(std::uint32_t id, std::span<std::int64_t> out) const {
    forEachValue(id, out.size(),
                 [&](std::uint64_t i, std::uint64_t n) { out[i] = static_cast<std::int64_t>(n); });
}

std::uint32_t HeightfieldPool::addIntegers(std::uint32_t width, std::uint32_t height,
                                           HeightMode mode, std::span<const std::int64_t> n) {
    const std::size_t id = m_index.size();
    if (std::uint64_t(width) * height != n.size())
        throw ValueError(hfName(id) + "size " + std::to_string(width) + " x " +
                         std::to_string(height) + " does not match " + std::to_string(n.size()) +
                         " integers");
    if (mode == HeightMode::Grid && !(m_step > 0.0))
        throw ValueError(hfName(id) + "Grid mode in a pool without a vertical step");
    std::vector<float> heights(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
        // Only the integers encode() makes of their heights give back this heightfield: a
        // FloatBits n is a 32-bit pattern, a Grid n the nearest multiple of its height.
        const bool inRange = mode == HeightMode::Grid ? std::fabs(double(n[i])) < 0x1p62
                                                      : n[i] >= 0 && n[i] <= INT64_C(0xFFFFFFFF);
        heights[i] = inRange ? heightOf(std::uint64_t(n[i]), mode, m_step) : 0.0f;
        if (!inRange || !std::isfinite(heights[i]) ||
            (mode == HeightMode::Grid && std::llround(double(heights[i]) / m_step) != n[i]))
            throw ValueError(hfName(id) + "integer " + std::to_string(n[i]) + " at (" +
                             std::to_string(i % width) + ", " + std::to_string(i / width) +
                             ") is not a height of its mode");
    }
    auto words = encode(width, height, heights);
    if (words[2] != static_cast<std::uint32_t>(mode))
        throw ValueError(hfName(id) + "its heights are not stored in the mode given");
    return append(words);
}

std::uint32_t HeightfieldPool::size() const { return std::uint32_t(m_index.size()); }

std::uint32_t HeightfieldPool::width(std::uint32_t id) const { return m_words[m_index[id]]; }

std::uint32_t HeightfieldPool::height(std::uint32_t id) const { return m_words[m_index[id] + 1]; }

HeightMode HeightfieldPool::mode(std::uint32_t id) const {
    return static_cast<HeightMode>(m_words[m_index[id] + 2] & 0xFFu);
}

HeightfieldBytes HeightfieldPool::bytes() const {
    HeightfieldBytes b;
    for (std::size_t i = 0; i < m_index.size(); ++i) {
        const std::uint64_t end = i + 1 < m_index.size() ? m_index[i + 1] : m_words.size();
        const Layout lay(width(std::uint32_t(i)), height(std::uint32_t(i)), m_block);
        const std::uint64_t descWords = kDescriptorWords * lay.blocks();
        b.headerBytes += kHeaderWords * 4 + sizeof(std::uint64_t);
        b.descriptorBytes += descWords * 4;
        b.dataBytes += (end - m_index[i] - kHeaderWords - descWords) * 4;
    }
    return b;
}

HeightfieldPool HeightfieldPool::fromStorage(double stepM, std::uint32_t blockSize,
                                             std::vector<std::uint64_t> index,
                                             std::vector<std::uint32_t> words) {
    HeightfieldPool pool(stepM, blockSize);
    if (index.size() > UINT32_MAX)
        throw ValueError("heightfield pool: too many heightfields");
    const std::uint64_t b = blockSize;
    for (std::size_t i = 0; i < index.size(); ++i) {
        const std::uint64_t start = index[i];
        const std::uint64_t end = i + 1 < index.size() ? index[i + 1] : words.size();
        if (start >= words.size() || end > words.size() || end < start)
            throw ValueError(hfName(i) + "header offset " + std::to_string(start) +
                             " is not increasing inside the " + std::to_string(words.size()) +
                             " words of the pool");
        const std::uint64_t span = end - start;
        if (span < kHeaderWords)
            throw ValueError(hfName(i) + "its " + std::to_string(span) +
                             " words do not hold a header");
        const std::uint32_t* hf = words.data() + start;
        const std::uint32_t w = hf[0], h = hf[1], modeWord = hf[2];
        if (w == 0 || h == 0)
            throw ValueError(hfName(i) + "size " + std::to_string(w) + " x " + std::to_string(h));
        if (modeWord > 1)
            throw ValueError(hfName(i) + "unknown mode word " + std::to_string(modeWord));
        if (static_cast<HeightMode>(modeWord) == HeightMode::Grid && !(stepM > 0.0))
            throw ValueError(hfName(i) + "Grid mode in a pool without a vertical step");
        const std::uint64_t nbx = ceilDiv(w, blockSize), nby = ceilDiv(h, blockSize);
        const std::uint64_t blocks = nbx * nby; // <= 2^64 / 4: w, h < 2^32
        if (blocks > (span - kHeaderWords) / kDescriptorWords)
            throw ValueError(hfName(i) + std::to_string(blocks) +
                             " block descriptors do not fit in " + std::to_string(span) + " words");
        const std::uint64_t dataSpan = span - kHeaderWords - kDescriptorWords * blocks;
        for (std::uint64_t by = 0; by < nby; ++by)
            for (std::uint64_t bx = 0; bx < nbx; ++bx) {
                const std::uint64_t r = mortonRank(nbx, nby, bx, by);
                const std::uint32_t d = hf[kHeaderWords + kDescriptorWords * r + 1];
                const std::uint32_t bits = d >> kOffsetBits;
                if (bits > 32)
                    throw ValueError(hfName(i) + "block " + std::to_string(r) + " has bit width " +
                                     std::to_string(bits) + " (at most 32)");
                const std::uint64_t count = std::min(b, w - bx * b) * std::min(b, h - by * b);
                const std::uint64_t need = bits ? (d & kOffsetMask) + dataWordsOf(count, bits) : 0;
                if (need > dataSpan)
                    throw ValueError(hfName(i) + "block " + std::to_string(r) +
                                     " data end at word " + std::to_string(need) + ", past its " +
                                     std::to_string(dataSpan) + " data words");
            }
    }
    pool.m_index = std::move(index);
    pool.m_words = std::move(words);
    return pool;
}

} // namespace strata::quadstack
