// What direct ray casting reads besides the QuadStack: the bounds (cell and node tops, entry
// min-max, effective gstacks) and the GPU records, against the stacks the QuadStack came from.

#include "strata/quadstack/QuadStackUpload.hpp"
#include "strata/quadstack/RayBounds.hpp"

#include "algebra/RandomStacks.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <limits>
#include <vector>

namespace strata::quadstack {
namespace {

// Every bound and effective gstack of qs against its source g, cell by cell.
void expectBoundsOf(const StackGrid& g, const QuadStack& qs) {
    const RayBounds b = computeRayBounds(qs);
    const QuadStackUpload up = makeQuadStackUpload(qs, b);
    const auto nodes = qs.nodes();
    const auto rects = qs.nodeRects();
    const auto mats = qs.entryMaterials();
    const std::uint32_t nx = g.grid().nx;
    ASSERT_EQ(b.cellTop.size(), g.cellCount());
    std::vector<std::uint32_t> parentOf(nodes.size(), 0);
    for (std::uint32_t n = 0; n < nodes.size(); ++n)
        if (!nodes[n].isLeaf())
            for (std::uint32_t c = 0; c < rects[n].childCount(); ++c) parentOf[nodes[n].firstChild + c] = n;
    ASSERT_EQ(up.nodes.size(), kUploadRecordWords * nodes.size());
    for (std::uint32_t n = 0; n < nodes.size(); ++n) {
        const CellRect& r = rects[n];
        const std::uint32_t* rec = &up.nodes[kUploadRecordWords * n];
        EXPECT_EQ(rec[0], nodes[n].firstChild);
        EXPECT_EQ(std::bit_cast<float>(rec[3]), b.nodeTop[n]);
        float top = 0.0f;
        for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
            for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                const auto st = g.stack(i + std::uint64_t(nx) * j);
                top = std::max(top, st.size() ? st.top.back() : 0.0f);
                if (!nodes[n].isLeaf()) continue;
                // A leaf's effective gstack is every one of its columns, bottom to top.
                const float cellTop = st.size() ? st.top.back() : 0.0f;
                EXPECT_EQ(b.cellTop[i + std::uint64_t(nx) * j], cellTop) << i << "," << j;
                // (An interval of the gstack that pinches out here has zero thickness.)
                std::vector<MaterialId> material;
                std::vector<float> tops;
                float below = 0.0f;
                for (std::uint32_t k = 0; k < rec[2]; ++k) {
                    const std::uint32_t e = up.effective[rec[1] + k];
                    const float h = qs.entryHeight(e, i, j);
                    ASSERT_NE(mats[e], kStar) << "leaf " << n;
                    ASSERT_GE(h, below) << "leaf " << n << " at " << i << "," << j;
                    if (h > below) material.push_back(mats[e]), tops.push_back(h);
                    below = h;
                }
                EXPECT_EQ(material, std::vector<MaterialId>(st.material.begin(), st.material.end()))
                    << "leaf " << n << " at " << i << "," << j;
                EXPECT_EQ(tops, std::vector<float>(st.top.begin(), st.top.end()));
            }
        EXPECT_EQ(b.nodeTop[n], top) << "node " << n;
        // A leaf's *-intervals (kept from its parent when it has no entries) have no thickness
        // over it: the upload may leave them out.
        if (nodes[n].isLeaf() && n != 0) {
            std::vector<std::uint32_t> eff;
            effectiveGstack(qs, b.effectiveOf(parentOf[n]), n, r, eff);
            for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j) {
                for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                    for (std::size_t k = 0; k < eff.size(); ++k) {
                        if (mats[eff[k]] != kStar) continue;
                        EXPECT_EQ(qs.entryHeight(eff[k], i, j),
                                  k ? qs.entryHeight(eff[k - 1], i, j) : 0.0f)
                            << "a * with thickness in leaf " << n;
                    }
                }
            }
        }
        // Every entry's bounds enclose its heights over its node.
        for (std::uint32_t e = nodes[n].entryBegin; e < nodes[n].entryBegin + nodes[n].entryCount; ++e) {
            float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
            for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
                for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                    lo = std::min(lo, qs.entryHeight(e, i, j));
                    hi = std::max(hi, qs.entryHeight(e, i, j));
                }
            EXPECT_EQ(b.entryMin[e], lo);
            EXPECT_EQ(b.entryMax[e], hi);
            const std::uint32_t* en = &up.entries[kUploadRecordWords * e];
            EXPECT_EQ(en[0], mats[e]);
            EXPECT_EQ(std::bit_cast<float>(en[2]), lo);
            EXPECT_EQ(std::bit_cast<float>(en[3]), hi);
        }
    }
    for (std::uint32_t h = 0; h < qs.heightfields().size(); ++h) {
        const std::uint32_t* f = &up.fields[kUploadRecordWords * h];
        EXPECT_EQ(f[0], qs.heightfields().index()[h]);
        EXPECT_EQ(f[1], rects[qs.heightfieldOwners()[h]].x0);
        EXPECT_EQ(f[2], rects[qs.heightfieldOwners()[h]].y0);
    }
}

TEST(RayBounds, RandomStacksWithEmptyCells) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        test::RandomStacksSpec r;
        r.nx = 3 + std::uint32_t(seed), r.ny = 2 + std::uint32_t(seed % 5);
        r.materials = std::uint32_t(1 + seed % 4);
        r.maxIntervals = 9;
        r.seed = seed;
        const StackGrid g = test::randomStacks(r);
        BuildOptions o;
        o.blockSize = seed % 2 ? 2 : 8;
        expectBoundsOf(g, buildQuadStack(g, o));
    }
}

TEST(RayBounds, LayeredModelAndOneCell) {
    test::LayeredSpec spec;
    spec.nx = 33, spec.ny = 17, spec.nz = 40, spec.layers = 6, spec.lenses = 3;
    const StackGrid g = buildStacks(test::makeLayeredVolume(spec));
    expectBoundsOf(g, buildQuadStack(g));
    spec.nx = spec.ny = 1;
    const StackGrid one = buildStacks(test::makeLayeredVolume(spec));
    expectBoundsOf(one, buildQuadStack(one));
}

} // namespace
} // namespace strata::quadstack
