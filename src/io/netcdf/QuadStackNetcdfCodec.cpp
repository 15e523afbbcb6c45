#include "io/netcdf/QuadStackNetcdfCodec.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <bit>
#include <optional>
#include <span>
#include <string>

namespace strata::io::qsnc {

namespace {
using quadstack::CellRect;
using quadstack::HeightfieldPool;
using quadstack::HeightMode;
using quadstack::Node;
using quadstack::QuadStack;

/// Bytes before the first heightfield: the block size, then the step as a little-endian double.
constexpr std::size_t kStreamHeaderBytes = 9;

[[noreturn]] void fail(const std::string& what) {
    throw ValueError("QuadStack file form: " + what);
}

std::string nodeAt(std::size_t n) { return "node " + std::to_string(n) + ": "; }
std::string hfAt(std::size_t h) { return "heightfield " + std::to_string(h) + ": "; }

/// The MED (LOCO-I) prediction of value (x, y) of a row-major heightfield from its decoded
/// neighbours: left a, previous row b, both c. Wrapping arithmetic: a corrupt stream gives
/// wrong values (rejected later), never signed overflow.
std::int64_t predict(const std::int64_t* v, std::size_t width, std::size_t x, std::size_t y) {
    const std::size_t i = y * width + x;
    if (y == 0) return x == 0 ? 0 : v[i - 1];
    if (x == 0) return v[i - width];
    const std::int64_t a = v[i - 1], b = v[i - width], c = v[i - width - 1];
    if (c >= std::max(a, b)) return std::min(a, b);
    if (c <= std::min(a, b)) return std::max(a, b);
    return static_cast<std::int64_t>(std::uint64_t(a) + std::uint64_t(b) - std::uint64_t(c));
}

/// The entries of the ancestors of node n, the parent's bottom to top, then the grandparent's,
/// ...: 1 + the rank of the first with heightfield hf, 0 if none has it.
std::uint32_t ancestorRef(std::span<const Node> nodes, const std::vector<std::uint32_t>& parent,
                          std::size_t n, std::span<const std::uint32_t> entryHf,
                          std::uint32_t hf) {
    std::uint64_t rank = 0;
    while (n != 0) {
        n = parent[n];
        const Node& a = nodes[n];
        for (std::uint32_t i = 0; i < a.entryCount; ++i, ++rank)
            if (entryHf[a.entryBegin + i] == hf) return std::uint32_t(rank + 1);
    }
    return 0;
}
} // namespace

CompactTree compactTree(const QuadStack& qs) {
    const auto nodes = qs.nodes();
    const auto entryHf = qs.entryHeightfields();
    const auto owners = qs.heightfieldOwners();
    const auto rects = qs.nodeRects();
    CompactTree out;
    out.split.reserve(nodes.size());
    out.entryCount.reserve(nodes.size());
    out.heightfieldRef.reserve(entryHf.size());
    std::vector<std::uint32_t> parent(nodes.size(), 0);
    std::uint64_t nextChild = 1, nextEntry = 0;
    std::uint32_t nextHf = 0;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        const Node& node = nodes[n];
        if (!node.isLeaf() && node.firstChild != nextChild)
            fail(nodeAt(n) + "children not numbered breadth first");
        for (std::uint32_t c = 0; !node.isLeaf() && c < rects[n].childCount(); ++c)
            parent[node.firstChild + c] = std::uint32_t(n);
        if (node.entryBegin != nextEntry) fail(nodeAt(n) + "entries not in node order");
        nextChild += node.isLeaf() ? 0 : rects[n].childCount();
        nextEntry += node.entryCount;
        out.split.push_back(node.isLeaf() ? 0 : 1);
        out.entryCount.push_back(node.entryCount);
        for (std::uint32_t e = node.entryBegin; e < node.entryBegin + node.entryCount; ++e) {
            const std::uint32_t hf = entryHf[e];
            if (hf > nextHf || (hf == nextHf && owners[hf] != n))
                fail("entry " + std::to_string(e) +
                     ": heightfields not numbered and owned in the order of their first entries");
            if (hf == nextHf) {
                out.heightfieldRef.push_back(0);
                ++nextHf;
                continue;
            }
            const std::uint32_t ref = ancestorRef(nodes, parent, n, entryHf, hf);
            if (ref == 0) fail("entry " + std::to_string(e) + ": heightfield of no ancestor entry");
            out.heightfieldRef.push_back(ref);
        }
    }
    if (nextEntry != entryHf.size()) fail("entries outside every gstack");
    if (nextHf != owners.size()) fail("heightfields no entry refers to");
    return out;
}

ExpandedTree expandTree(std::uint32_t nx, std::uint32_t ny, const CompactTree& stored,
                        std::size_t entries) {
    const std::size_t n = stored.split.size();
    if (stored.entryCount.size() != n || stored.heightfieldRef.size() != entries)
        fail("tree arrays of different lengths");
    ExpandedTree out;
    out.nodes.resize(n);
    std::vector<CellRect> rects(n);
    std::vector<std::uint32_t> parent(n, 0);
    if (n > 0) rects[0] = {0, 0, nx, ny};
    std::uint64_t nextChild = 1, nextEntry = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (k >= nextChild) fail(nodeAt(k) + "not the child of any node");
        Node& node = out.nodes[k];
        node.entryBegin = std::uint32_t(std::min<std::uint64_t>(nextEntry, UINT32_MAX));
        node.entryCount = stored.entryCount[k];
        nextEntry += node.entryCount;
        if (nextEntry > entries) fail(nodeAt(k) + "entries beyond the entry table");
        if (stored.split[k] > 1)
            fail(nodeAt(k) + "split flag " + std::to_string(stored.split[k]) + " (0 or 1)");
        if (stored.split[k] == 0) continue;
        const std::uint32_t count = rects[k].childCount();
        if (count == 0) fail(nodeAt(k) + "a single cell with children");
        if (nextChild + count > n) fail(nodeAt(k) + "children beyond the node table");
        node.firstChild = std::uint32_t(nextChild);
        for (std::uint32_t c = 0; c < count; ++c) {
            rects[nextChild + c] = rects[k].child(c);
            parent[nextChild + c] = std::uint32_t(k);
        }
        nextChild += count;
    }
    if (nextEntry != entries) fail("entry " + std::to_string(nextEntry) + ": in no gstack");
    out.entryHeightfield.reserve(entries);
    for (std::size_t k = 0; k < n; ++k)
        for (std::uint64_t e = out.nodes[k].entryBegin;
             e < out.nodes[k].entryBegin + std::uint64_t(out.nodes[k].entryCount); ++e) {
            const std::uint32_t ref = stored.heightfieldRef[e];
            if (ref == 0) {
                out.entryHeightfield.push_back(std::uint32_t(out.heightfieldOwner.size()));
                out.heightfieldOwner.push_back(std::uint32_t(k));
                out.ownerRect.push_back(rects[k]);
                continue;
            }
            // Ancestors come before k, so their entries are decoded already; whole gstacks
            // are skipped, so a forged reference costs the depth of the tree, not its entries.
            std::uint64_t skip = ref - 1;
            std::size_t a = k;
            bool found = false;
            while (a != 0 && !found) {
                a = parent[a];
                found = skip < out.nodes[a].entryCount;
                if (!found) skip -= out.nodes[a].entryCount;
            }
            if (!found)
                fail("entry " + std::to_string(e) + ": heightfield reference " +
                     std::to_string(ref) + " beyond the entries of the node's ancestors");
            out.entryHeightfield.push_back(out.entryHeightfield[out.nodes[a].entryBegin + skip]);
        }
    return out;
}

std::vector<std::uint8_t> heightfieldResiduals(const HeightfieldPool& pool) {
    std::vector<std::uint8_t> out;
    out.push_back(std::uint8_t(pool.blockSize()));
    const auto step = std::bit_cast<std::uint64_t>(pool.step());
    for (unsigned b = 0; b < 8; ++b) out.push_back(std::uint8_t(step >> (8 * b)));
    std::vector<std::int64_t> v;
    for (std::uint32_t h = 0; h < pool.size(); ++h) {
        const std::size_t w = pool.width(h), rows = pool.height(h);
        v.resize(w * rows);
        pool.integers(h, v);
        out.push_back(static_cast<std::uint8_t>(pool.mode(h)));
        for (std::size_t y = 0; y < rows; ++y)
            for (std::size_t x = 0; x < w; ++x) {
                const std::uint64_t r =
                    std::uint64_t(v[y * w + x]) - std::uint64_t(predict(v.data(), w, x, y));
                std::uint64_t z = (r << 1) ^ std::uint64_t(static_cast<std::int64_t>(r) >> 63);
                for (; z >= 0x80; z >>= 7) out.push_back(std::uint8_t(z | 0x80));
                out.push_back(std::uint8_t(z));
            }
    }
    return out;
}

HeightfieldPool poolFromResiduals(const std::vector<CellRect>& rects,
                                  const std::vector<std::uint8_t>& residuals) {
    if (residuals.size() < kStreamHeaderBytes)
        fail("the residual stream lacks its " + std::to_string(kStreamHeaderBytes) +
             "-byte header");
    std::uint64_t step = 0;
    for (unsigned b = 0; b < 8; ++b) step |= std::uint64_t(residuals[1 + b]) << (8 * b);
    std::optional<HeightfieldPool> made;
    try {
        made.emplace(std::bit_cast<double>(step), residuals[0]);
    } catch (const ValueError& e) {
        fail(e.what());
    }
    HeightfieldPool& pool = *made;
    // Every mode and value takes at least one byte: bound them before any is allocated.
    std::uint64_t values = kStreamHeaderBytes + rects.size();
    for (const CellRect& r : rects) values += std::uint64_t(r.width) * r.height;
    if (values > residuals.size())
        fail(std::to_string(rects.size()) + " heightfields of " +
             std::to_string(values - kStreamHeaderBytes - rects.size()) +
             " values in all need more than the " +
             std::to_string(residuals.size()) + " residual bytes");
    std::size_t at = kStreamHeaderBytes;
    std::vector<std::int64_t> v;
    for (std::size_t h = 0; h < rects.size(); ++h) {
        const std::uint8_t mode = residuals[at++];
        if (mode > 1) fail(hfAt(h) + "unknown mode " + std::to_string(mode));
        const std::size_t w = rects[h].width, rows = rects[h].height;
        v.resize(w * rows);
        for (std::size_t y = 0; y < rows; ++y)
            for (std::size_t x = 0; x < w; ++x) {
                std::uint64_t z = 0;
                for (unsigned shift = 0;; shift += 7) {
                    if (at == residuals.size()) fail(hfAt(h) + "residual stream ends early");
                    const std::uint8_t b = residuals[at++];
                    if (shift == 63 && b > 1)
                        fail(hfAt(h) + "residual at byte " + std::to_string(at - 1) +
                             " exceeds 64 bits");
                    z |= std::uint64_t(b & 0x7F) << shift;
                    if (!(b & 0x80)) break;
                }
                const std::uint64_t r = (z >> 1) ^ (0 - (z & 1));
                v[y * w + x] = static_cast<std::int64_t>(
                    r + std::uint64_t(predict(v.data(), w, x, y)));
            }
        try {
            pool.addIntegers(rects[h].width, rects[h].height, static_cast<HeightMode>(mode),
                             v);
        } catch (const ValueError& e) {
            fail(e.what());
        }
    }
    if (at != residuals.size())
        fail(std::to_string(residuals.size() - at) + " residual bytes after the last heightfield");
    return std::move(pool);
}

} // namespace strata::io::qsnc
