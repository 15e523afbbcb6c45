#include "strata/model/ScatterInterpolator.hpp"

#include "DelaunayTriangulation.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace strata::model {

std::string_view interpolatorName(InterpolatorKind kind) {
    switch (kind) {
    case InterpolatorKind::Nearest:
        return "nearest";
    case InterpolatorKind::Idw:
        return "idw";
    case InterpolatorKind::Kriging:
        return "kriging";
    case InterpolatorKind::Linear:
        return "linear";
    case InterpolatorKind::UniversalKriging:
        return "universal-kriging";
    case InterpolatorKind::Auto:
        return "auto";
    }
    return "?";
}

std::optional<InterpolatorKind> parseInterpolatorKind(std::string_view name) {
    for (auto k :
         {InterpolatorKind::Nearest, InterpolatorKind::Idw, InterpolatorKind::Kriging,
          InterpolatorKind::Linear, InterpolatorKind::UniversalKriging, InterpolatorKind::Auto})
        if (interpolatorName(k) == name)
            return k;
    return std::nullopt;
}

namespace {
// Below this distance a query coincides with a data point and takes its value, metres^2.
constexpr double kCoincident2 = 1e-18;

// Solve the dense system a x = b in place (row-major, size m) by Gaussian elimination with
// partial pivoting; false if a pivot is below `tol` times the largest entry of a.
bool solveInPlace(std::vector<double>& a, std::vector<double>& b, std::size_t m, double tol) {
    double scale = 0.0;
    for (double v : a)
        scale = std::max(scale, std::abs(v));
    if (!(scale > 0.0))
        return false;
    for (std::size_t c = 0; c < m; ++c) {
        std::size_t piv = c;
        for (std::size_t r = c + 1; r < m; ++r)
            if (std::abs(a[r * m + c]) > std::abs(a[piv * m + c]))
                piv = r;
        if (!(std::abs(a[piv * m + c]) > tol * scale))
            return false;
        if (piv != c) {
            for (std::size_t k = 0; k < m; ++k)
                std::swap(a[c * m + k], a[piv * m + k]);
            std::swap(b[c], b[piv]);
        }
        for (std::size_t r = c + 1; r < m; ++r) {
            double f = a[r * m + c] / a[c * m + c];
            if (f == 0.0)
                continue;
            for (std::size_t k = c; k < m; ++k)
                a[r * m + k] -= f * a[c * m + k];
            b[r] -= f * b[c];
        }
    }
    for (std::size_t c = m; c-- > 0;) {
        double s = b[c];
        for (std::size_t k = c + 1; k < m; ++k)
            s -= a[c * m + k] * b[k];
        b[c] = s / a[c * m + c];
    }
    return true;
}

// Centroid and second moments (sums of squared and crossed offsets) of n points.
struct Spread {
    double mx = 0, my = 0, sxx = 0, sxy = 0, syy = 0;
};

// `point(i)` gives point i of n (> 0).
template <class PointAt> Spread spreadOf(std::size_t n, PointAt point) {
    Spread s;
    for (std::size_t i = 0; i < n; ++i)
        s.mx += point(i).x, s.my += point(i).y;
    s.mx /= double(n), s.my /= double(n);
    for (std::size_t i = 0; i < n; ++i) {
        double dx = point(i).x - s.mx, dy = point(i).y - s.my;
        s.sxx += dx * dx, s.sxy += dx * dy, s.syy += dy * dy;
    }
    return s;
}

// Residuals of the least-squares plane z = a + b x + c y through the points (of the mean
// where the points are fewer than 3 or collinear): what universal kriging's variogram sees.
std::vector<double> planeResiduals(const std::vector<Point2>& points,
                                   const std::vector<double>& values) {
    auto s = spreadOf(points.size(), [&](std::size_t i) { return points[i]; });
    double mz = 0;
    for (double v : values)
        mz += v;
    mz /= double(values.size());
    double sxz = 0, syz = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        double dz = values[i] - mz;
        sxz += (points[i].x - s.mx) * dz, syz += (points[i].y - s.my) * dz;
    }
    double det = s.sxx * s.syy - s.sxy * s.sxy;
    double b = 0, c = 0;
    if (det > 1e-9 * (s.sxx + s.syy) * (s.sxx + s.syy)) // not collinear
        b = (sxz * s.syy - syz * s.sxy) / det, c = (syz * s.sxx - sxz * s.sxy) / det;
    std::vector<double> r(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        r[i] = values[i] - mz - b * (points[i].x - s.mx) - c * (points[i].y - s.my);
    return r;
}

// True if the neighbours span a plane well enough to estimate a linear drift from them: at
// least 3, and the smaller principal spread at least 1e-3 of the larger (a scale-free test).
bool spreadsInTwoDimensions(const KdTree& tree, const std::vector<Neighbour>& near) {
    if (near.size() < 3)
        return false;
    auto s = spreadOf(near.size(), [&](std::size_t i) { return tree.point(near[i].index); });
    double tr = s.sxx + s.syy, det = s.sxx * s.syy - s.sxy * s.sxy;
    double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    double big = 0.5 * tr + disc, small = 0.5 * tr - disc;
    return big > 0.0 && small > 1e-6 * big; // eigenvalues of the spread, squared lengths
}
} // namespace

ScatterInterpolator::ScatterInterpolator(std::vector<Point2> points, std::vector<double> values,
                                         const InterpolatorOptions& options)
    : m_tree(points), m_values(std::move(values)), m_options(options) {
    if (m_values.empty())
        throw ValueError("interpolator: no data points");
    if (m_values.size() != points.size())
        throw ValueError("interpolator: " + std::to_string(points.size()) + " points but " +
                         std::to_string(m_values.size()) + " values");
    for (std::size_t i = 0; i < m_values.size(); ++i)
        if (!std::isfinite(m_values[i]))
            throw ValueError("interpolator: value " + std::to_string(i) + " is not finite");
    if (!(options.idwPower > 0.0))
        throw ValueError("interpolator: IDW power " + std::to_string(options.idwPower) +
                         " is not > 0");
    if (!(options.searchRadiusM >= 0.0))
        throw ValueError("interpolator: search radius " + std::to_string(options.searchRadiusM) +
                         " m is not >= 0");
    m_options.neighbours = std::max<std::uint32_t>(options.neighbours, 1);
    m_options.driftNeighbours = std::max<std::uint32_t>(options.driftNeighbours, 1);
    if (options.kind == InterpolatorKind::Auto)
        m_options.kind = chooseInterpolator(points, m_values, m_options);
    auto [lo, hi] = std::minmax_element(m_values.begin(), m_values.end());
    m_isConstant = *lo == *hi;
    if (m_options.kind == InterpolatorKind::Kriging && !m_isConstant) {
        VariogramOptions vo;
        vo.model = options.variogram;
        m_variogram = fitVariogram(points, m_values, vo);
    }
    if (m_options.kind == InterpolatorKind::UniversalKriging && !m_isConstant) {
        VariogramOptions vo;
        vo.model = options.variogram;
        m_variogram = fitVariogram(points, planeResiduals(points, m_values), vo);
        m_boxMin = m_boxMax = points.front();
        for (const auto& p : points) {
            m_boxMin = {std::min(m_boxMin.x, p.x), std::min(m_boxMin.y, p.y)};
            m_boxMax = {std::max(m_boxMax.x, p.x), std::max(m_boxMax.y, p.y)};
        }
        if (!(m_variogram->sill() > 0.0)) { // the data are a plane: any variogram reproduces it
            auto fallback = fitVariogram(points, m_values, vo);
            m_variogram = fallback.sill() > 0.0
                              ? fallback
                              : Variogram{VariogramModel::Exponential, 0.0, 1.0, 1.0, 0.0, true};
        }
    }
    if (m_options.kind == InterpolatorKind::Linear && !m_isConstant) {
        // One vertex per position: the lowest index there; its next duplicate takes over when
        // it is held out.
        auto n = std::uint32_t(points.size());
        std::vector<std::uint32_t> ids;
        m_twin.assign(n, KdTree::kNoExclude);
        std::vector<std::uint32_t> rep(n);
        NeighbourQuery q;
        q.k = 4;
        for (std::uint32_t i = 0; i < n; ++i) {
            rep[i] = i;
            for (const auto& nb : m_tree.nearest(points[i].x, points[i].y, q).neighbours)
                if (nb.index < i && nb.dist2 < kCoincident2) {
                    rep[i] = rep[nb.index];
                    break;
                }
            if (rep[i] == i)
                ids.push_back(i);
            else if (m_twin[rep[i]] == KdTree::kNoExclude)
                m_twin[rep[i]] = i;
        }
        m_triangulation = std::make_shared<const detail::DelaunayTriangulation>(points, ids, true);
        m_points = std::move(points);
    }
}

double ScatterInterpolator::predictExcluding(double x, double y, std::uint32_t exclude) const {
    if (m_values.size() == 1 && exclude == 0)
        return std::numeric_limits<double>::quiet_NaN();
    if (m_isConstant)
        return m_values.front();
    NeighbourQuery q;
    q.exclude = exclude;
    if (m_options.kind == InterpolatorKind::Nearest || m_options.kind == InterpolatorKind::Linear) {
        q.k = 1;
    } else {
        q.k = m_options.kind == InterpolatorKind::UniversalKriging ? m_options.driftNeighbours
                                                                   : m_options.neighbours;
        if (m_options.searchRadiusM > 0.0)
            q.maxDistM = m_options.searchRadiusM;
    }
    auto near = m_tree.nearest(x, y, q).neighbours;
    if (near.empty()) { // nothing within the search radius: the nearest point decides
        q.k = 1;
        q.maxDistM = std::numeric_limits<double>::infinity();
        near = m_tree.nearest(x, y, q).neighbours;
        if (near.empty())
            return std::numeric_limits<double>::quiet_NaN(); // non-finite query
    }
    if (near.front().dist2 < kCoincident2)
        return m_values[near.front().index];
    if (m_options.kind == InterpolatorKind::Linear) // the nearest decides outside the hull
        return linear(x, y, exclude, m_values[near.front().index]);
    if (near.size() == 1)
        return m_values[near.front().index];
    if (m_options.kind == InterpolatorKind::Kriging)
        return krige(x, y, near, false);
    if (m_options.kind == InterpolatorKind::UniversalKriging)
        return krige(x, y, near, spreadsInTwoDimensions(m_tree, near));
    return idw(x, y, near);
}

double ScatterInterpolator::linear(double x, double y, std::uint32_t exclude,
                                   double nearestValue) const {
    const auto& tri = *m_triangulation;
    // The value at a vertex (the lowest index at its position, or its twin if that is out).
    auto value = [&](std::uint32_t v) { return m_values[v == exclude ? m_twin[v] : v]; };
    auto blend = [&](const detail::DelaunayTriangulation::Location& l) {
        double z = 0.0;
        for (std::size_t k = 0; k < 3; ++k)
            z += l.weight[k] * value(l.vertex[k]);
        return std::isfinite(z) ? z : nearestValue;
    };
    bool removed = exclude < m_twin.size() && m_twin[exclude] == KdTree::kNoExclude &&
                   !tri.neighbours(exclude).empty();
    auto l = tri.locate(x, y);
    if (!removed) // the excluded point, if any, is not a vertex of its own
        return l ? blend(*l) : nearestValue;
    if (!l) // outside the hull with the point, so outside without it
        return nearestValue;
    if (std::find(l->vertex.begin(), l->vertex.end(), exclude) == l->vertex.end())
        return blend(*l); // a triangle that does not touch the point stays without it
    auto around = tri.neighbours(exclude);
    detail::DelaunayTriangulation local(m_points, around, false);
    auto m = local.locate(x, y);
    return m ? blend(*m) : nearestValue;
}

double ScatterInterpolator::idw(double, double, const std::vector<Neighbour>& near) const {
    double sw = 0.0, swz = 0.0;
    double half = 0.5 * m_options.idwPower;
    // Distances relative to the nearest keep the weights in range for any power and scale.
    double d0 = near.front().dist2;
    for (const auto& n : near) {
        double w = std::pow(d0 / n.dist2, half);
        sw += w, swz += w * m_values[n.index];
    }
    return swz / sw;
}

double ScatterInterpolator::krige(double x, double y, const std::vector<Neighbour>& near,
                                  bool drift) const {
    const auto& vg = *m_variogram;
    double sill = vg.sill();
    if (!(sill > 0.0))
        return idw(x, y, near);
    // Unknowns: n weights, then one Lagrange multiplier per drift term (1, and with a drift
    // the x and y offsets from the query, scaled by the farthest neighbour to order 1).
    std::size_t n = near.size(), terms = drift ? 3 : 1, m = n + terms;
    double scale = std::sqrt(near.back().dist2);
    // The drift at the query, relative to it: 0 inside the box, the way back to the box outside.
    double driftX = (std::clamp(x, m_boxMin.x, m_boxMax.x) - x) / scale;
    double driftY = (std::clamp(y, m_boxMin.y, m_boxMax.y) - y) / scale;
    thread_local std::vector<double> a, b, base;
    base.assign(m * m, 0.0);
    // Covariances divided by the sill: entries of order 1 next to the drift rows.
    for (std::size_t i = 0; i < n; ++i) {
        const auto& pi = m_tree.point(near[i].index);
        base[i * m + i] = 1.0;
        for (std::size_t j = i + 1; j < n; ++j) {
            const auto& pj = m_tree.point(near[j].index);
            double c = vg.covariance(std::hypot(pi.x - pj.x, pi.y - pj.y)) / sill;
            base[i * m + j] = base[j * m + i] = c;
        }
        base[i * m + n] = base[n * m + i] = 1.0;
        if (drift) {
            double fx = (pi.x - x) / scale, fy = (pi.y - y) / scale;
            base[i * m + n + 1] = base[(n + 1) * m + i] = fx;
            base[i * m + n + 2] = base[(n + 2) * m + i] = fy;
        }
    }
    for (double ridge : {1e-10, 1e-6, 1e-3}) {
        a = base;
        b.assign(m, 0.0);
        b[n] = 1.0; // the weights sum to 1
        if (drift)
            b[n + 1] = driftX, b[n + 2] = driftY;
        for (std::size_t i = 0; i < n; ++i) {
            a[i * m + i] += ridge;
            b[i] = vg.covariance(std::sqrt(near[i].dist2)) / sill;
        }
        if (!solveInPlace(a, b, m, 1e-12))
            continue;
        double z = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            z += b[i] * m_values[near[i].index];
        if (std::isfinite(z))
            return z;
    }
    return drift ? krige(x, y, near, false) : idw(x, y, near);
}

double leaveOneOutRmse(const std::vector<Point2>& points, const std::vector<double>& values,
                       const InterpolatorOptions& options) {
    if (options.kind == InterpolatorKind::Auto)
        throw ValueError("leaveOneOutRmse: needs a single interpolator, not auto");
    if (points.size() < 2 || points.size() != values.size())
        return std::numeric_limits<double>::quiet_NaN();
    ScatterInterpolator s(points, values, options);
    auto n = std::int64_t(points.size());
    double sum2 = 0.0;
    // Small sets run serially: waking threads costs more than a few hundred folds.
#pragma omp parallel for reduction(+ : sum2) schedule(dynamic, 16) if (n >= 256)
    for (std::int64_t i = 0; i < n; ++i) {
        const auto& p = points[std::size_t(i)];
        double e = s.predictExcluding(p.x, p.y, std::uint32_t(i)) - values[std::size_t(i)];
        sum2 += e * e;
    }
    return std::sqrt(sum2 / double(n));
}

std::vector<InterpolatorKind> autoCandidates(std::size_t points) {
    std::vector<InterpolatorKind> out{InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                      InterpolatorKind::Kriging};
    if (points <= kLinearAutoMaxPoints)
        out.push_back(InterpolatorKind::Linear);
    out.push_back(InterpolatorKind::UniversalKriging);
    return out;
}

InterpolatorKind chooseInterpolator(const std::vector<Point2>& points,
                                    const std::vector<double>& values,
                                    const InterpolatorOptions& options) {
    auto best = InterpolatorKind::Nearest;
    double bestRmse = std::numeric_limits<double>::infinity();
    for (auto kind : autoCandidates(points.size())) {
        auto o = options;
        o.kind = kind;
        double r = leaveOneOutRmse(points, values, o);
        if (r < bestRmse) // strictly: ties stay with the simpler kind tried first
            best = kind, bestRmse = r;
    }
    return best;
}

} // namespace strata::model
