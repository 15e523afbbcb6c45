#include "strata/algebra/Distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace strata::algebra {

namespace {

constexpr std::size_t kLeafColumns = 4;

/// Squared distance from p to an axis-aligned box {xmin, xmax, ymin, ymax, zmin, zmax}; 0
/// inside or on it.
double boxDistance2(const double* box, const Point3& p) {
    const double hx = std::max({0.0, box[0] - p.x, p.x - box[1]});
    const double hy = std::max({0.0, box[2] - p.y, p.y - box[3]});
    const double hz = std::max({0.0, box[4] - p.z, p.z - box[5]});
    return hx * hx + hy * hy + hz * hz;
}

} // namespace

MaterialDistanceIndex::MaterialDistanceIndex(const StackGrid& model, MaterialId material) {
    const Grid2D& g = model.grid();
    const double zb = model.zBase();
    for (std::uint64_t cell = 0; cell < model.cellCount(); ++cell) {
        const auto s = model.stack(cell);
        const std::uint64_t first = m_lo.size();
        for (std::size_t k = 0; k < s.size(); ++k) {
            if (s.material[k] != material)
                continue;
            const double lo = k ? zb + double(s.top[k - 1]) : zb;
            const double hi = zb + double(s.top[k]);
            if (m_lo.size() > first && m_hi.back() == lo)
                m_hi.back() = hi; // same material again above: one run
            else {
                m_lo.push_back(lo);
                m_hi.push_back(hi);
            }
        }
        if (m_lo.size() == first)
            continue;
        const auto ij = g.cellIndex(cell);
        m_columns.push_back({g.x0 + double(ij.i) * g.dx, g.x0 + double(ij.i + 1) * g.dx,
                             g.y0 + double(ij.j) * g.dy, g.y0 + double(ij.j + 1) * g.dy, first,
                             std::uint32_t(m_lo.size() - first)});
    }
    if (m_columns.empty())
        return;
    std::vector<std::uint32_t> order(m_columns.size());
    std::iota(order.begin(), order.end(), 0u);
    m_nodes.emplace_back();
    fill(0, order, 0, order.size());
    // Leaves name ranges of `order`: store the columns in that order.
    std::vector<Column> sorted;
    sorted.reserve(m_columns.size());
    for (auto c : order)
        sorted.push_back(m_columns[c]);
    m_columns = std::move(sorted);
}

void MaterialDistanceIndex::fill(std::uint32_t node, std::vector<std::uint32_t>& order,
                                 std::size_t b, std::size_t e) {
    double box[6] = {
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t k = b; k < e; ++k) {
        const Column& c = m_columns[order[k]];
        box[0] = std::min(box[0], c.x0);
        box[1] = std::max(box[1], c.x1);
        box[2] = std::min(box[2], c.y0);
        box[3] = std::max(box[3], c.y1);
        box[4] = std::min(box[4], m_lo[c.first]);
        box[5] = std::max(box[5], m_hi[c.first + c.count - 1]);
    }
    std::copy(box, box + 6, m_nodes[node].box);
    if (e - b <= kLeafColumns) {
        m_nodes[node].left = std::uint32_t(b);
        m_nodes[node].count = std::uint32_t(e - b);
        return;
    }
    // Median split across the longer side; ties broken by column number, so the tree is the
    // same on every run.
    const bool alongX = box[1] - box[0] >= box[3] - box[2];
    auto key = [&](std::uint32_t c) {
        const Column& col = m_columns[c];
        return alongX ? col.x0 + col.x1 : col.y0 + col.y1;
    };
    const std::size_t mid = b + (e - b) / 2;
    std::nth_element(order.begin() + std::ptrdiff_t(b), order.begin() + std::ptrdiff_t(mid),
                     order.begin() + std::ptrdiff_t(e), [&](std::uint32_t l, std::uint32_t r) {
                         const double kl = key(l), kr = key(r);
                         return kl < kr || (kl == kr && l < r);
                     });
    const auto left = std::uint32_t(m_nodes.size());
    m_nodes.emplace_back();
    m_nodes.emplace_back();
    m_nodes[node].left = left;
    m_nodes[node].count = 0;
    fill(left, order, b, mid);
    fill(left + 1, order, mid, e);
}

double MaterialDistanceIndex::columnDistance2(const Column& c, const Point3& p) const {
    const double hx = std::max({0.0, c.x0 - p.x, p.x - c.x1});
    const double hy = std::max({0.0, c.y0 - p.y, p.y - c.y1});
    // The nearest run in z: the first whose top is at or above p.z, or the one below it.
    const double* lo = m_lo.data() + c.first;
    const double* hi = m_hi.data() + c.first;
    const std::size_t t = std::size_t(std::lower_bound(hi, hi + c.count, p.z) - hi);
    double hz = std::numeric_limits<double>::infinity();
    if (t < c.count)
        hz = std::max(0.0, lo[t] - p.z);
    if (t > 0)
        hz = std::min(hz, p.z - hi[t - 1]);
    return hx * hx + hy * hy + hz * hz;
}

double MaterialDistanceIndex::distance(const Point3& p) const {
    double best2 = std::numeric_limits<double>::infinity();
    if (m_nodes.empty())
        return best2;
    // Depth is at most about log2(columns) + 1, and each level leaves at most one node behind.
    std::uint32_t stack[128];
    int sp = 0;
    stack[sp++] = 0;
    while (sp) {
        const Node& n = m_nodes[stack[--sp]];
        if (!(boxDistance2(n.box, p) < best2))
            continue;
        if (n.count) {
            for (std::uint32_t k = n.left; k < n.left + n.count; ++k)
                best2 = std::min(best2, columnDistance2(m_columns[k], p));
            continue;
        }
        const double dl = boxDistance2(m_nodes[n.left].box, p);
        const double dr = boxDistance2(m_nodes[n.left + 1].box, p);
        // Nearer child on top of the stack: it is searched first and tightens best2.
        if (dl <= dr) {
            if (dr < best2)
                stack[sp++] = n.left + 1;
            if (dl < best2)
                stack[sp++] = n.left;
        } else {
            if (dl < best2)
                stack[sp++] = n.left;
            if (dr < best2)
                stack[sp++] = n.left + 1;
        }
    }
    return std::sqrt(best2);
}

} // namespace strata::algebra
