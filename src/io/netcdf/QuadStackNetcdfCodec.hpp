#pragma once
// Private to io/netcdf: the compact file form of a QuadStack's tree, entry references and
// heightfields (layout version 2). What follows from the structure is not stored: children
// are numbered breadth first (as buildQuadStack numbers them), a node's entries follow its
// predecessor's, a heightfield belongs to the node of its first entry (later ones name an
// entry of an ancestor with the same heightfield: small numbers), and heightfields are
// stored as residuals of their integers, which deflate far better than the packed words.

#include "strata/quadstack/QuadStack.hpp"

#include <cstdint>
#include <vector>

namespace strata::io::qsnc {

/// The tree and entry references of a QuadStack in their stored form.
struct CompactTree {
    std::vector<std::uint8_t> split;           ///< per node: 1 if it has children
    std::vector<std::uint32_t> entryCount;     ///< per node: entries of its gstack
    std::vector<std::uint32_t> heightfieldRef; ///< per entry: 0 = the next new heightfield,
                                               ///< else 1 + rank of an ancestor entry with it
};

/// The stored form of `qs`. Throws ValueError if `qs` is not in the order that form implies
/// (children numbered breadth first, entries in node order, heightfields numbered in the
/// order of their first entries, each owned by that entry's node).
CompactTree compactTree(const quadstack::QuadStack& qs);

/// The tree and references rebuilt from their stored form.
struct ExpandedTree {
    std::vector<quadstack::Node> nodes;           ///< the nodes
    std::vector<std::uint32_t> entryHeightfield;  ///< heightfield of every entry
    std::vector<std::uint32_t> heightfieldOwner;  ///< owner node of every heightfield
    std::vector<quadstack::CellRect> ownerRect;   ///< rectangle of every heightfield's owner
};

/// Inverse of compactTree for a grid of nx x ny cells (entry counts and back references as
/// many as the stored arrays hold). Throws ValueError naming the node or entry for stored
/// values that describe no tree (children of a single cell or beyond the node table, entries
/// beyond the entry table, a reference beyond the ancestors' entries).
ExpandedTree expandTree(std::uint32_t nx, std::uint32_t ny, const CompactTree& stored,
                        std::size_t entries);

/// The residual stream of `pool`: its block size (a byte) and step (a little-endian double),
/// kept in checksummed data as a changed one would silently give other heights; then every
/// heightfield in id order: a byte of its mode, then
/// its integers row-major, each minus the MED (LOCO-I) prediction from its left, lower and lower-left neighbours,
/// zig-zag mapped and written as LEB128 bytes (7 bits a byte, low first).
std::vector<std::uint8_t> heightfieldResiduals(const quadstack::HeightfieldPool& pool);

/// The pool whose heightfields have the sizes of `rects` and the stream `residuals` (inverse
/// of heightfieldResiduals). Throws ValueError naming the heightfield
/// for a stream too short, too long, with a bad block size or step, or decoding to integers
/// that are no heights of their mode.
quadstack::HeightfieldPool poolFromResiduals(const std::vector<quadstack::CellRect>& rects,
                                             const std::vector<std::uint8_t>& residuals);

} // namespace strata::io::qsnc
