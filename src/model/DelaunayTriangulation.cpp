#include "DelaunayTriangulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace strata::model::detail {

namespace {
// Twice the signed area of (a, b, c) in normalised units; below this it counts as zero.
constexpr double kAreaEps = 1e-12;
// Barycentric weights down to -kInsideEps still count as inside (points on an edge).
constexpr double kInsideEps = 1e-9;
// Half-size of the super-triangle, in normalised units (the data span about [-1, 1]).
constexpr double kSuper = 1e3;

struct Circle {
    double cx, cy, r2;
};
} // namespace

DelaunayTriangulation::DelaunayTriangulation(const std::vector<Point2>& points,
                                             std::span<const std::uint32_t> ids, bool withAdjacency)
    : m_ids(ids.begin(), ids.end()) {
    if (withAdjacency)
        m_adjStart.assign(points.size() + 1, 0);
    std::size_t n = m_ids.size();
    if (n < 3)
        return;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (auto id : m_ids) {
        x0 = std::min(x0, points[id].x), x1 = std::max(x1, points[id].x);
        y0 = std::min(y0, points[id].y), y1 = std::max(y1, points[id].y);
    }
    double half = 0.5 * std::max(x1 - x0, y1 - y0);
    if (!(half > 0.0))
        return;
    m_cx = 0.5 * (x0 + x1), m_cy = 0.5 * (y0 + y1), m_inv = 1.0 / half;
    m_p.reserve(n + 3);
    for (auto id : m_ids)
        m_p.push_back(norm(points[id].x, points[id].y));
    // Super-triangle vertices n, n + 1, n + 2 (counter-clockwise), containing [-1, 1]^2.
    m_p.push_back({-2.0 * kSuper, -kSuper});
    m_p.push_back({2.0 * kSuper, -kSuper});
    m_p.push_back({0.0, 2.0 * kSuper});
    auto orient = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const auto &pa = m_p[a], &pb = m_p[b], &pc = m_p[c];
        return (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
    };
    auto circle = [&](const std::array<std::uint32_t, 3>& t) {
        const auto &a = m_p[t[0]], &b = m_p[t[1]], &c = m_p[t[2]];
        double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
        double d = 2.0 * (bx * cy - by * cx);
        if (!(std::abs(d) > kAreaEps * kAreaEps)) // degenerate: any later point removes it
            return Circle{a.x, a.y, std::numeric_limits<double>::infinity()};
        double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
        double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
        return Circle{a.x + ux, a.y + uy, ux * ux + uy * uy};
    };
    std::vector<std::array<std::uint32_t, 3>> tris{
        {std::uint32_t(n), std::uint32_t(n + 1), std::uint32_t(n + 2)}};
    std::vector<Circle> circles{circle(tris[0])};
    std::vector<std::array<std::uint32_t, 3>> keep;
    std::vector<Circle> keepC;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (std::uint32_t i = 0; i < n; ++i) {
        const auto& p = m_p[i];
        keep.clear(), keepC.clear(), edges.clear();
        for (std::size_t t = 0; t < tris.size(); ++t) {
            const auto& c = circles[t];
            double dx = p.x - c.cx, dy = p.y - c.cy;
            if (dx * dx + dy * dy <= c.r2 * (1.0 + 1e-12)) { // bad: its edges bound the cavity
                for (int e = 0; e < 3; ++e) {
                    auto a = tris[t][std::size_t(e)], b = tris[t][std::size_t((e + 1) % 3)];
                    ++edges[{std::min(a, b), std::max(a, b)}];
                }
            } else {
                keep.push_back(tris[t]), keepC.push_back(c);
            }
        }
        for (const auto& [e, count] : edges) {
            if (count != 1)
                continue;
            std::array<std::uint32_t, 3> t{e.first, e.second, i};
            if (orient(t[0], t[1], t[2]) < 0.0)
                std::swap(t[0], t[1]);
            keep.push_back(t), keepC.push_back(circle(t));
        }
        tris.swap(keep), circles.swap(keepC);
    }
    for (const auto& t : tris)
        if (t[0] < n && t[1] < n && t[2] < n && orient(t[0], t[1], t[2]) > kAreaEps)
            m_tris.push_back(t);
    m_p.resize(n);
    if (m_tris.empty())
        return;
    if (withAdjacency) {
        std::vector<std::vector<std::uint32_t>> adj(n);
        for (const auto& t : m_tris)
            for (int e = 0; e < 3; ++e) {
                adj[t[std::size_t(e)]].push_back(m_ids[t[std::size_t((e + 1) % 3)]]);
                adj[t[std::size_t((e + 1) % 3)]].push_back(m_ids[t[std::size_t(e)]]);
            }
        std::vector<std::vector<std::uint32_t>> byId(points.size());
        for (std::size_t v = 0; v < n; ++v) {
            std::sort(adj[v].begin(), adj[v].end());
            adj[v].erase(std::unique(adj[v].begin(), adj[v].end()), adj[v].end());
            byId[m_ids[v]] = std::move(adj[v]);
        }
        for (std::size_t id = 0; id < points.size(); ++id) {
            m_adjStart[id + 1] = m_adjStart[id] + std::uint32_t(byId[id].size());
            m_adj.insert(m_adj.end(), byId[id].begin(), byId[id].end());
        }
    }
    // Bucket grid: about one triangle per cell, each triangle in the cells its box touches.
    double gx1 = -INFINITY, gy1 = -INFINITY;
    m_gx0 = m_gy0 = INFINITY;
    for (const auto& q : m_p) {
        m_gx0 = std::min(m_gx0, q.x), gx1 = std::max(gx1, q.x);
        m_gy0 = std::min(m_gy0, q.y), gy1 = std::max(gy1, q.y);
    }
    double side = std::max(gx1 - m_gx0, gy1 - m_gy0);
    auto cellsPerSide = std::max<std::uint32_t>(1, std::uint32_t(std::sqrt(double(m_tris.size()))));
    m_gcell = side / double(cellsPerSide) * (1.0 + 1e-9);
    m_gnx = std::max<std::uint32_t>(1, std::uint32_t((gx1 - m_gx0) / m_gcell) + 1);
    m_gny = std::max<std::uint32_t>(1, std::uint32_t((gy1 - m_gy0) / m_gcell) + 1);
    auto cellOf = [&](double v, double v0, std::uint32_t nc) {
        auto c = std::int64_t(std::floor((v - v0) / m_gcell));
        return std::uint32_t(std::clamp<std::int64_t>(c, 0, std::int64_t(nc) - 1));
    };
    std::vector<std::vector<std::uint32_t>> buckets(std::size_t(m_gnx) * m_gny);
    for (std::uint32_t t = 0; t < m_tris.size(); ++t) {
        const auto &a = m_p[m_tris[t][0]], &b = m_p[m_tris[t][1]], &c = m_p[m_tris[t][2]];
        auto cx0 = cellOf(std::min({a.x, b.x, c.x}) - 1e-9, m_gx0, m_gnx);
        auto cx1 = cellOf(std::max({a.x, b.x, c.x}) + 1e-9, m_gx0, m_gnx);
        auto cy0 = cellOf(std::min({a.y, b.y, c.y}) - 1e-9, m_gy0, m_gny);
        auto cy1 = cellOf(std::max({a.y, b.y, c.y}) + 1e-9, m_gy0, m_gny);
        for (auto cy = cy0; cy <= cy1; ++cy)
            for (auto cx = cx0; cx <= cx1; ++cx)
                buckets[std::size_t(cy) * m_gnx + cx].push_back(t);
    }
    m_bucketStart.assign(buckets.size() + 1, 0);
    for (std::size_t b = 0; b < buckets.size(); ++b) {
        m_bucketStart[b + 1] = m_bucketStart[b] + std::uint32_t(buckets[b].size());
        m_bucketTris.insert(m_bucketTris.end(), buckets[b].begin(), buckets[b].end());
    }
}

std::optional<DelaunayTriangulation::Location> DelaunayTriangulation::inTriangle(std::size_t t,
                                                                                 P q) const {
    const auto &a = m_p[m_tris[t][0]], &b = m_p[m_tris[t][1]], &c = m_p[m_tris[t][2]];
    double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); // > kAreaEps
    double wa = ((b.x - q.x) * (c.y - q.y) - (b.y - q.y) * (c.x - q.x)) / area;
    double wb = ((c.x - q.x) * (a.y - q.y) - (c.y - q.y) * (a.x - q.x)) / area;
    double wc = 1.0 - wa - wb;
    if (!(wa >= -kInsideEps && wb >= -kInsideEps && wc >= -kInsideEps))
        return std::nullopt;
    return Location{{m_ids[m_tris[t][0]], m_ids[m_tris[t][1]], m_ids[m_tris[t][2]]}, {wa, wb, wc}};
}

std::optional<DelaunayTriangulation::Location> DelaunayTriangulation::locate(double x,
                                                                             double y) const {
    if (m_tris.empty() || !std::isfinite(x) || !std::isfinite(y))
        return std::nullopt;
    auto q = norm(x, y);
    double fx = std::floor((q.x - m_gx0) / m_gcell), fy = std::floor((q.y - m_gy0) / m_gcell);
    // Just outside the grid (on its edge within rounding) the border cell still decides.
    if (fx < -1.0 || fy < -1.0 || fx > double(m_gnx) || fy > double(m_gny))
        return std::nullopt;
    auto cx = std::uint32_t(std::clamp(fx, 0.0, double(m_gnx - 1)));
    auto cy = std::uint32_t(std::clamp(fy, 0.0, double(m_gny - 1)));
    auto b = std::size_t(cy) * m_gnx + cx;
    for (auto k = m_bucketStart[b]; k < m_bucketStart[b + 1]; ++k)
        if (auto l = inTriangle(m_bucketTris[k], q))
            return l;
    return std::nullopt;
}

std::span<const std::uint32_t> DelaunayTriangulation::neighbours(std::uint32_t id) const {
    if (std::size_t(id) + 1 >= m_adjStart.size())
        return {};
    return {m_adj.data() + m_adjStart[id], m_adj.data() + m_adjStart[id + 1]};
}

} // namespace strata::model::detail
