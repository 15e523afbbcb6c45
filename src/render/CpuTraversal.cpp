// The CPU ray pass: exact (cell DDA + analytic interval crossings) and stepped traversals.
// Mirrors the GLSL of GlShaders.cpp in double precision; keep the two in step.

#include "strata/render/CpuRenderer.hpp"

#include "strata/core/GridSampling.hpp"
#include "strata/util/Error.hpp"

#include <glm/geometric.hpp>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace strata::render {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Front-to-back accumulation along one ray, with the opaque vector element (if any) that
/// the ray meets at distance vecT.
struct Accum {
    glm::dvec3 rgb{0.0};
    double alpha = 0.0;
    double depth = kInf;
    double vecT = kInf;
    glm::dvec3 vecRgb{0.0};
    bool done() const { return alpha >= kOpaqueAlpha; }
    // The vector element: opaque, so the ray ends there.
    void hitVector() {
        if (vecT == kInf) return;
        if (depth == kInf) depth = vecT;
        rgb += (1.0 - alpha) * vecRgb;
        alpha = 1.0;
        vecT = kInf;
    }
    // A segment [ta, tb] of material shade `m` seen through `factor` (borehole context);
    // `realPerT` real metres per unit of t. A vector element inside the segment cuts it there.
    void add(const MaterialShade& m, double factor, double ta, double tb, double realPerT) {
        if (ta >= vecT) return hitVector();
        const double te = std::min(tb, vecT);
        const double realLen = (te - ta) * realPerT;
        if (m.sigma != 0.0 && factor != 0.0 && realLen > 0.0) {
            const double a = (std::isinf(m.sigma) ? 1.0 : -std::expm1(-m.sigma * realLen)) * factor;
            if (depth == kInf) depth = ta;
            rgb += (1.0 - alpha) * a * m.rgb;
            alpha += (1.0 - alpha) * a;
        }
        if (tb >= vecT) hitVector();
    }
};

/// The part [t0, t1] of the ray inside the box and on the kept side of every plane.
bool clipRay(const Scene& s, const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) {
    t0 = 0.0;
    t1 = kInf;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < s.boxLo[a] || o[a] > s.boxHi[a]) return false;
            continue;
        }
        double ta = (s.boxLo[a] - o[a]) / d[a], tb = (s.boxHi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    for (const auto& p : s.planes) {
        const double dn = glm::dot(d, p.normal), s0 = glm::dot(o - p.point, p.normal);
        if (dn == 0.0) {
            if (s0 > 0.0) return false;
            continue;
        }
        const double t = -s0 / dn;
        if (dn > 0.0) t1 = std::min(t1, t);
        else t0 = std::max(t0, t);
    }
    return t0 < t1;
}

class Tracer {
  public:
    /// A tracer of a grid's stacks (the upload view gives each cell's top).
    Tracer(const StackGrid& g, const StackUpload& u, const Scene& s)
        : m_grid(&g), m_up(&u), m_s(s), m_flags(g.cellFlags()) {}
    /// A tracer whose subclass supplies the columns (the QuadStack's).
    Tracer(const Scene& s, std::span<const std::uint8_t> flags) : m_s(s), m_flags(flags) {}
    virtual ~Tracer() = default;

    Accum trace(const glm::dvec3& o, const glm::dvec3& d, std::size_t pixel) const {
        Accum acc;
        if (m_s.vectors) {
            const auto* v = &m_s.vectors->rgba[4 * pixel];
            acc.vecT = v[0];
            acc.vecRgb = {v[1], v[2], v[3]};
        }
        traceVolume(o, d, acc);
        acc.hitVector(); // a vector element behind everything, or outside the model
        return acc;
    }

  protected:
    void traceVolume(const glm::dvec3& o, const glm::dvec3& d, Accum& acc) const {
        double t0, t1;
        if (!clipRay(m_s, o, d, t0, t1)) return;
        if (m_s.features.cutaway) {
            // The eye is the box's centre: the ray leaves it at the nearest face.
            const glm::dvec3 ad = glm::abs(d);
            double te = kInf;
            for (int a = 0; a < 3; ++a)
                if (ad[a] > 0.0) te = std::min(te, m_s.cutawayHalf[a] / ad[a]);
            t0 = std::max(t0, te);
            if (!(t0 < t1)) return;
        }
        const double realPerT = glm::length(glm::dvec3(d.x, d.y, d.z / m_s.zScale));
        if (m_s.features.stepped) stepped(o, d, t0, t1, realPerT, acc);
        else exact(o, d, t0, t1, realPerT, acc);
    }

    /// The exact traversal of [t0, t1], inside the box and the kept side of the planes.
    virtual void exact(const glm::dvec3& o, const glm::dvec3& d, double t0, double t1,
                       double realPerT, Accum& acc) const {
        cells(o, d, t0, t1, realPerT, {0, 0, m_s.nx, m_s.ny}, m_up->cellTop, acc,
              [&](std::uint64_t c) { return m_grid->stack(c); });
    }

    double cellFactor(std::uint64_t c) const {
        if (!m_s.features.boreholes) return 1.0;
        return (m_flags[c] & kCellFlagBorehole) ? 1.0 : m_s.contextOpacity;
    }

    // The colour of a stack's top seen at local (x, y): the draped image blended over `base`.
    glm::dvec3 draped(const glm::dvec3& base, double x, double y) const {
        const auto& dr = *m_s.drape;
        const double r = sampleBilinear(dr.grid, dr.r, x, y);
        if (std::isnan(r)) return base;
        const glm::dvec3 img{r, sampleBilinear(dr.grid, dr.g, x, y), sampleBilinear(dr.grid, dr.b, x, y)};
        return base + (img - base) * dr.blend;
    }

    // Composite interval kk of `st` over [ta, tb]; `topFace`: the ray entered through the top
    // of the stack, where a draped image shows.
    void segment(const StackView& st, std::size_t kk, const glm::dvec3& o, const glm::dvec3& d,
                 double ta, double tb, double realPerT, double factor, bool topFace,
                 Accum& acc) const {
        const auto& m = m_s.shades[st.material[kk]];
        if (topFace && m_s.drape && m.sigma != 0.0) {
            const glm::dvec3 p = o + d * ta;
            acc.add({draped(m.rgb, p.x, p.y), m.sigma}, factor, ta, tb, realPerT);
            return;
        }
        acc.add(m, factor, ta, tb, realPerT);
    }

    // The intervals of cell c's stack `st` crossed by the ray over [t, tEnd]; the caller has
    // checked that the ray passes below the cell's top there.
    void column(std::uint64_t c, const StackView& st, const glm::dvec3& o, const glm::dvec3& d,
                double t, double tEnd, double realPerT, Accum& acc) const {
        const double zs = m_s.zScale;
        const double za = o.z + d.z * t;
        const double factor = cellFactor(c);
        if (factor == 0.0) return;
        const std::size_t n = st.size();
        if (n == 0) return; // rounding can put a ray a hair below a top of 0
        const auto topAt = [&](std::size_t k) { return double(st.top[k]) * zs; };
        // First interval whose top is at or above za.
        std::size_t k = std::size_t(
            std::lower_bound(st.top.begin(), st.top.end(), za,
                             [&](float top, double z) { return double(top) * zs < z; }) -
            st.top.begin());
        const auto add = [&](std::size_t kk, double ta, double tb, bool topFace = false) {
            segment(st, kk, o, d, ta, tb, realPerT, factor, topFace, acc);
        };
        if (d.z < 0.0) {
            // Entering at (or, within rounding, just below) the stack's top: the top face,
            // where a draped image shows. The tolerance is a 1e-5 share of the box height.
            bool topFace = k == n || (k + 1 == n && za >= topAt(k) - 1e-5 * m_s.boxHi.z);
            if (k == n) { // above the stack: enter at its top
                k = n - 1;
                t = std::max(t, (topAt(k) - o.z) / d.z);
            }
            for (;;) {
                if (t >= tEnd) return;
                const double below = k > 0 ? topAt(k - 1) : 0.0;
                const double tb = std::min(tEnd, (below - o.z) / d.z);
                add(k, t, tb, topFace);
                topFace = false;
                if (acc.done() || k == 0) return;
                t = tb;
                --k;
            }
        } else if (d.z > 0.0) {
            for (; k < n && t < tEnd; ++k) {
                const double tb = std::min(tEnd, (topAt(k) - o.z) / d.z);
                add(k, t, tb);
                if (acc.done()) return;
                t = tb;
            }
        } else if (k < n && za > 0.0) {
            add(k, t, tEnd);
        }
    }

    // The 2-D DDA over the cells of `r` crossed over [t0, t1] (which must lie over r), each
    // cell's column from `columnOf` unless the ray passes above `cellTop`'s top of the cell.
    template <class ColumnOf>
    void cells(const glm::dvec3& o, const glm::dvec3& d, double t0, double t1, double realPerT,
               const quadstack::CellRect& r, std::span<const float> cellTop, Accum& acc,
               const ColumnOf& columnOf) const {
        const double dx = m_s.dx, dy = m_s.dy;
        const glm::dvec3 p = o + d * t0;
        auto i = std::int64_t(std::clamp(std::floor(p.x / dx), double(r.x0), double(r.x0 + r.width - 1)));
        auto j = std::int64_t(std::clamp(std::floor(p.y / dy), double(r.y0), double(r.y0 + r.height - 1)));
        const int si = d.x > 0 ? 1 : -1, sj = d.y > 0 ? 1 : -1;
        const double tdx = d.x != 0.0 ? dx / std::abs(d.x) : kInf;
        const double tdy = d.y != 0.0 ? dy / std::abs(d.y) : kInf;
        double tmx = d.x != 0.0 ? (double(i + (d.x > 0)) * dx - o.x) / d.x : kInf;
        double tmy = d.y != 0.0 ? (double(j + (d.y > 0)) * dy - o.y) / d.y : kInf;
        double t = t0;
        for (;;) {
            const double te = std::min({tmx, tmy, t1});
            const std::uint64_t c = std::uint64_t(i) + std::uint64_t(m_s.nx) * std::uint64_t(j);
            if (std::min(o.z + d.z * t, o.z + d.z * te) < double(cellTop[c]) * m_s.zScale)
                column(c, columnOf(c), o, d, t, te, realPerT, acc);
            if (acc.done() || te >= t1) return;
            t = te;
            if (tmx <= tmy) {
                i += si;
                tmx += tdx;
                if (i < std::int64_t(r.x0) || i >= std::int64_t(r.x0 + r.width)) return;
            } else {
                j += sj;
                tmy += tdy;
                if (j < std::int64_t(r.y0) || j >= std::int64_t(r.y0 + r.height)) return;
            }
        }
    }

    void stepped(const glm::dvec3& o, const glm::dvec3& d, double t0, double t1, double realPerT,
                 Accum& acc) const {
        const double h = m_s.stepLength, zs = m_s.zScale;
        for (double t = t0 + 0.5 * h; t < t1; t += h) {
            const glm::dvec3 p = o + d * t;
            const auto i = std::uint64_t(std::clamp(std::floor(p.x / m_s.dx), 0.0, double(m_s.nx - 1)));
            const auto j = std::uint64_t(std::clamp(std::floor(p.y / m_s.dy), 0.0, double(m_s.ny - 1)));
            const std::uint64_t c = i + std::uint64_t(m_s.nx) * j;
            if (p.z > double(m_up->cellTop[c]) * zs || p.z <= 0.0) continue;
            const double factor = cellFactor(c);
            if (factor == 0.0) continue;
            const auto st = m_grid->stack(c);
            const auto k = std::size_t(
                std::lower_bound(st.top.begin(), st.top.end(), p.z,
                                 [&](float top, double z) { return double(top) * zs < z; }) -
                st.top.begin());
            if (k == st.size()) continue;
            // The first sample below a stack's top along the ray shows the draped image.
            const bool topFace = k + 1 == st.size() && d.z < 0.0 &&
                                 p.z > double(st.top[k]) * zs + h * d.z;
            segment(st, k, o, d, t - 0.5 * h, t + 0.5 * h, realPerT, factor, topFace, acc);
            if (acc.done()) return;
        }
    }

    const StackGrid* m_grid = nullptr;
    const StackUpload* m_up = nullptr;
    const Scene& m_s;
    std::span<const std::uint8_t> m_flags;
};

/// The QuadStack ray caster (thesis 7.3): the quadtree first (a node whose highest top is
/// below the ray is skipped whole; children in the order the ray meets them), then the
/// interval level (a segment that stays between the bounds of one interval of the node's
/// effective gstack is composited at once, without visiting cells), then the heightfields,
/// cell by cell, in the leaves. Exact mode; the segments are the stack renderer's.
class QuadStackTracer : public Tracer {
  public:
    QuadStackTracer(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                    const Scene& s)
        : Tracer(s, qs.cellFlags()), m_qs(qs), m_b(bounds), m_rects(qs.nodeRects()),
          m_whole(!s.drape && !s.features.boreholes) {}

  protected:
    void exact(const glm::dvec3& o, const glm::dvec3& d, double t0, double t1, double realPerT,
               Accum& acc) const override {
        if (!m_rects.empty() && overRect(m_rects[0], o, d, t0, t1))
            visit(0, {}, o, d, t0, t1, realPerT, acc);
    }

  private:
    // [a, b] narrowed to the part of the ray over the rectangle's footprint.
    bool overRect(const quadstack::CellRect& r, const glm::dvec3& o, const glm::dvec3& d,
                  double& a, double& b) const {
        const double lo[2] = {r.x0 * m_s.dx, r.y0 * m_s.dy};
        const double hi[2] = {(r.x0 + r.width) * m_s.dx, (r.y0 + r.height) * m_s.dy};
        for (int k = 0; k < 2; ++k) {
            if (d[k] == 0.0) {
                if (o[k] < lo[k] || o[k] > hi[k]) return false;
                continue;
            }
            double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
            if (ta > tb) std::swap(ta, tb);
            a = std::max(a, ta);
            b = std::min(b, tb);
        }
        return a < b;
    }

    // Node n for the part [a, b] of the ray over its rectangle.
    void visit(std::uint32_t n, std::span<const std::uint32_t> parentEff, const glm::dvec3& o,
               const glm::dvec3& d, double a, double b, double realPerT, Accum& acc) const {
        const quadstack::CellRect& r = m_rects[n];
        const double zs = m_s.zScale;
        const double zlo = std::min(o.z + d.z * a, o.z + d.z * b);
        const double zhi = std::max(o.z + d.z * a, o.z + d.z * b);
        if (zlo >= double(m_b.nodeTop[n]) * zs) return; // empty space above the whole node
        const quadstack::Node& node = m_qs.nodes()[n];
        // A leaf's effective gstack is merged here, where a ray meets it (see RayBounds).
        thread_local std::vector<std::uint32_t> leafEff;
        if (node.isLeaf() && n != 0) quadstack::effectiveGstack(m_qs, parentEff, n, r, leafEff);
        const std::span<const std::uint32_t> eff =
            node.isLeaf() && n != 0 ? std::span<const std::uint32_t>(leafEff) : m_b.effectiveOf(n);
        const auto mats = m_qs.entryMaterials();
        if (m_whole) {
            double below = 0.0; // highest bottom of the entry, over its node
            for (std::uint32_t e : eff) {
                if (zlo > below * zs && zhi <= double(m_b.entryMin[e]) * zs) {
                    if (mats[e] == quadstack::kStar) break; // the children tell
                    acc.add(m_s.shades[mats[e]], 1.0, a, b, realPerT);
                    return;
                }
                below = std::max(below, double(m_b.entryMax[e]));
                if (below * zs >= zhi) break;
            }
        }
        if (node.isLeaf()) {
            const auto columnOf = [&](std::uint64_t c) {
                thread_local std::vector<MaterialId> material;
                thread_local std::vector<float> top;
                material.clear();
                top.clear();
                const auto i = std::uint32_t(c % m_s.nx), j = std::uint32_t(c / m_s.nx);
                for (std::uint32_t e : eff)
                    if (mats[e] != quadstack::kStar) {
                        material.push_back(mats[e]);
                        top.push_back(m_qs.entryHeight(e, i, j));
                    }
                return StackView{material, top};
            };
            cells(o, d, a, b, realPerT, r, m_b.cellTop, acc, columnOf);
            return;
        }
        // Children in the order the ray meets them: [a, b] cut where it crosses the node's
        // split lines, each piece in the child under its middle.
        const std::uint32_t wl = (r.width + 1) / 2, hl = (r.height + 1) / 2;
        std::array<double, 4> cut{a, b, b, b};
        std::size_t cuts = 1;
        if (r.width > 1 && d.x != 0.0) {
            const double t = (double(r.x0 + wl) * m_s.dx - o.x) / d.x;
            if (t > a && t < b) cut[cuts++] = t;
        }
        if (r.height > 1 && d.y != 0.0) {
            const double t = (double(r.y0 + hl) * m_s.dy - o.y) / d.y;
            if (t > a && t < b) cut[cuts++] = t;
        }
        cut[cuts] = b;
        if (cuts == 3 && cut[2] < cut[1]) std::swap(cut[1], cut[2]);
        for (std::size_t k = 0; k < cuts && !acc.done(); ++k) {
            const double s0 = cut[k], s1 = cut[k + 1];
            const glm::dvec3 p = o + d * (0.5 * (s0 + s1));
            const auto i = std::uint32_t(std::clamp(std::floor(p.x / m_s.dx), double(r.x0),
                                                    double(r.x0 + r.width - 1)));
            const auto j = std::uint32_t(std::clamp(std::floor(p.y / m_s.dy), double(r.y0),
                                                    double(r.y0 + r.height - 1)));
            visit(node.firstChild + r.childAt(i, j), eff, o, d, s0, s1, realPerT, acc);
        }
    }

    const quadstack::QuadStack& m_qs;
    const quadstack::RayBounds& m_b;
    const std::vector<quadstack::CellRect> m_rects;
    const bool m_whole; // whole segments may be composited at once (no per-cell colour)
};

// One ray per pixel centre through `tracer`.
RayBuffers castRays(const Tracer& tracer, const Scene& scene, unsigned threads) {
    const auto& cam = scene.camera;
    RayBuffers out;
    out.width = cam.width;
    out.height = cam.height;
    const std::size_t n = std::size_t(cam.width) * cam.height;
    out.rgba.assign(4 * n, 0.0f);
    out.depth.assign(n, std::numeric_limits<float>::infinity());
    const int nthreads = threads ? int(threads) : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 4) num_threads(nthreads)
    for (std::int64_t y = 0; y < std::int64_t(cam.height); ++y)
        for (std::uint32_t x = 0; x < cam.width; ++x) {
            const auto d = cam.rayDirection(x + 0.5, double(y) + 0.5);
            const std::size_t p = std::size_t(y) * cam.width + x;
            const auto a = tracer.trace(cam.eye, d, p);
            out.rgba[4 * p + 0] = float(a.rgb.r);
            out.rgba[4 * p + 1] = float(a.rgb.g);
            out.rgba[4 * p + 2] = float(a.rgb.b);
            out.rgba[4 * p + 3] = float(a.alpha);
            out.depth[p] = float(a.depth);
        }
    return out;
}
} // namespace

RayBuffers castRaysCpu(const StackGrid& grid, const StackUpload& upload, const Scene& scene,
                       unsigned threads) {
    return castRays(Tracer(grid, upload, scene), scene, threads);
}

RayBuffers castRaysCpu(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                       const Scene& scene, unsigned threads) {
    if (scene.features.stepped)
        throw UnsupportedError("render: a QuadStack is ray cast in exact mode only; render its "
                               "stacks for the stepped mode");
    return castRays(QuadStackTracer(qs, bounds, scene), scene, threads);
}

RenderedImage renderCpu(const StackGrid& grid, const StackUpload& upload, const Scene& scene,
                        unsigned threads) {
    return shadeCpu(castRaysCpu(grid, upload, scene, threads), scene, threads);
}

} // namespace strata::render
