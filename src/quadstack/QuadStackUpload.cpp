// The GPU records of a QuadStack (see QuadStackUpload.hpp).

#include "strata/quadstack/QuadStackUpload.hpp"

#include "strata/util/Error.hpp"

#include <bit>
#include <vector>
#include <string>

namespace strata::quadstack {

namespace {
void refuse(const std::string& what) {
    throw UnsupportedError("render (OpenGL): the QuadStack's " + what +
                           " cannot be addressed with 32-bit indices in a shader; use --cpu");
}
} // namespace

QuadStackUpload makeQuadStackUpload(const QuadStack& qs, const RayBounds& bounds) {
    QuadStackUpload up;
    const auto nodes = qs.nodes();
    const auto rects = qs.nodeRects();
    const auto& pool = qs.heightfields();
    if (pool.words().size() >= UINT32_MAX) refuse("heightfield pool");
    up.pool = pool.rowMajorDescriptorWords();
    up.step = pool.step();
    up.blockSize = pool.blockSize();

    // Effective gstacks: internal nodes' from the bounds, each leaf's merged from its parent's.
    const auto mats = qs.entryMaterials();
    up.nodes.resize(kUploadRecordWords * nodes.size());
    std::vector<std::uint32_t> leaf;
    const auto place = [&](std::uint32_t n, std::span<const std::uint32_t> list) {
        if (up.effective.size() + list.size() >= UINT32_MAX) refuse("effective gstacks");
        std::uint32_t* rec = &up.nodes[kUploadRecordWords * n];
        rec[0] = nodes[n].firstChild;
        rec[1] = std::uint32_t(up.effective.size());
        rec[2] = std::uint32_t(list.size());
        rec[3] = std::bit_cast<std::uint32_t>(bounds.nodeTop[n]);
        up.effective.insert(up.effective.end(), list.begin(), list.end());
    };
    if (!nodes.empty()) place(0, bounds.effectiveOf(0));
    for (std::uint32_t n = 0; n < nodes.size(); ++n) {
        if (nodes[n].isLeaf()) continue;
        for (std::uint32_t c = 0; c < rects[n].childCount(); ++c) {
            const std::uint32_t child = nodes[n].firstChild + c;
            if (nodes[child].isLeaf()) {
                // A leaf without entries keeps its parent's *-intervals, which have no
                // thickness over it (there is nothing they stand for): a shader reading the
                // leaf's columns must not meet them.
                effectiveGstack(qs, bounds.effectiveOf(n), child, rects[child], leaf);
                std::erase_if(leaf, [&](std::uint32_t e) { return mats[e] == kStar; });
                place(child, leaf);
            } else {
                place(child, bounds.effectiveOf(child));
            }
        }
    }

    const auto hfOf = qs.entryHeightfields();
    up.entries.resize(kUploadRecordWords * mats.size());
    for (std::size_t e = 0; e < mats.size(); ++e) {
        std::uint32_t* rec = &up.entries[kUploadRecordWords * e];
        rec[0] = mats[e];
        rec[1] = hfOf[e];
        rec[2] = std::bit_cast<std::uint32_t>(bounds.entryMin[e]);
        rec[3] = std::bit_cast<std::uint32_t>(bounds.entryMax[e]);
    }

    const auto owners = qs.heightfieldOwners();
    const auto index = pool.index();
    up.fields.resize(kUploadRecordWords * owners.size());
    for (std::size_t h = 0; h < owners.size(); ++h) {
        std::uint32_t* rec = &up.fields[kUploadRecordWords * h];
        rec[0] = std::uint32_t(index[h]);
        rec[1] = rects[owners[h]].x0;
        rec[2] = rects[owners[h]].y0;
        rec[3] = 0;
    }
    return up;
}

} // namespace strata::quadstack
