#include "strata/model/KdTree.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace strata::model {

namespace {
// Ranges this small are scanned linearly: cheaper than descending for so few points.
constexpr std::uint32_t kLeafSize = 8;

bool worse(const Neighbour& a, const Neighbour& b) {
    return a.dist2 < b.dist2 || (a.dist2 == b.dist2 && a.index < b.index);
}
} // namespace

struct KdTree::Search {
    double x = 0.0, y = 0.0;
    double limit2 = 0.0; // squared search radius
    std::uint32_t k = 1;
    std::uint32_t exclude = kNoExclude;
    std::uint32_t visited = 0;
    std::vector<Neighbour> heap; // max-heap on (dist2, index): the worst kept neighbour first

    // Squared distance beyond which nothing can enter the result.
    double bound() const { return heap.size() < k ? limit2 : heap.front().dist2; }

    void offer(std::uint32_t index, const Point2& p) {
        ++visited;
        if (index == exclude)
            return;
        double ddx = p.x - x, ddy = p.y - y;
        Neighbour n{index, ddx * ddx + ddy * ddy};
        if (!(n.dist2 < limit2))
            return;
        if (heap.size() < k) {
            heap.push_back(n);
            std::push_heap(heap.begin(), heap.end(), worse);
        } else if (worse(n, heap.front())) {
            std::pop_heap(heap.begin(), heap.end(), worse);
            heap.back() = n;
            std::push_heap(heap.begin(), heap.end(), worse);
        }
    }
};

KdTree::KdTree(std::vector<Point2> points) : m_points(std::move(points)) {
    if (m_points.size() >= kNoExclude)
        throw ValueError("k-d tree: " + std::to_string(m_points.size()) +
                         " points exceed the limit of 2^32 - 2");
    for (std::size_t i = 0; i < m_points.size(); ++i)
        if (!std::isfinite(m_points[i].x) || !std::isfinite(m_points[i].y))
            throw ValueError("k-d tree: point " + std::to_string(i) +
                             " has a non-finite coordinate");
    auto n = static_cast<std::uint32_t>(m_points.size());
    m_order.resize(n);
    std::iota(m_order.begin(), m_order.end(), 0u);
    m_axis.assign(n, 0);
    build(0, n);
    m_tree.resize(n);
    for (std::uint32_t p = 0; p < n; ++p)
        m_tree[p] = m_points[m_order[p]];
}

void KdTree::build(std::uint32_t begin, std::uint32_t end) {
    if (end - begin <= kLeafSize)
        return;
    double minX = m_points[m_order[begin]].x, maxX = minX;
    double minY = m_points[m_order[begin]].y, maxY = minY;
    for (auto p = begin; p < end; ++p) {
        const auto& pt = m_points[m_order[p]];
        minX = std::min(minX, pt.x), maxX = std::max(maxX, pt.x);
        minY = std::min(minY, pt.y), maxY = std::max(maxY, pt.y);
    }
    std::uint8_t axis = (maxY - minY) > (maxX - minX) ? 1 : 0;
    auto mid = begin + (end - begin) / 2;
    auto coord = [&](std::uint32_t idx) { return axis ? m_points[idx].y : m_points[idx].x; };
    std::nth_element(m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return coord(a) < coord(b); });
    m_axis[mid] = axis;
    build(begin, mid);
    build(mid + 1, end);
}

void KdTree::visit(Search& s, std::uint32_t begin, std::uint32_t end) const {
    if (end - begin <= kLeafSize) {
        for (auto p = begin; p < end; ++p)
            s.offer(m_order[p], m_tree[p]);
        return;
    }
    auto mid = begin + (end - begin) / 2;
    const auto& pt = m_tree[mid];
    s.offer(m_order[mid], pt);
    double diff = m_axis[mid] ? s.y - pt.y : s.x - pt.x;
    bool left = diff < 0.0;
    if (left)
        visit(s, begin, mid);
    else
        visit(s, mid + 1, end);
    // <= rather than <: a point on the splitting line may tie with the worst kept one and win
    // on its lower index, which keeps results independent of the tree's shape.
    if (diff * diff <= s.bound()) {
        if (left)
            visit(s, mid + 1, end);
        else
            visit(s, begin, mid);
    }
}

NeighbourResult KdTree::nearest(double x, double y, const NeighbourQuery& q) const {
    Search s;
    s.x = x;
    s.y = y;
    s.k = std::max<std::uint32_t>(q.k, 1);
    s.limit2 = q.maxDistM * q.maxDistM;
    s.exclude = q.exclude;
    s.heap.reserve(s.k);
    if (!m_tree.empty() && std::isfinite(x) && std::isfinite(y))
        visit(s, 0, static_cast<std::uint32_t>(m_tree.size()));
    std::sort_heap(s.heap.begin(), s.heap.end(), worse);
    return {std::move(s.heap), s.visited};
}

} // namespace strata::model
