// Vector layers to a per-pixel depth + colour buffer, on the CPU, for both renderers.

#include "strata/render/Scene.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace strata::render {

namespace {
class Rasteriser {
  public:
    Rasteriser(const Scene& s, VectorOverlay& out) : m_s(s), m_out(out) {}

    // Screen position (pixels, row 0 at the top) and distance of a local point; false behind
    // the eye.
    bool project(const glm::dvec3& p, double& px, double& py, double& t) const {
        const auto& c = m_s.camera;
        const glm::dvec3 v = p - c.eye;
        const double z = glm::dot(v, c.forward);
        if (!(z > 1e-9)) return false;
        px = (glm::dot(v, c.right) / (z * c.tanHalfFovX()) + 1.0) * 0.5 * c.width;
        py = (1.0 - glm::dot(v, c.up) / (z * c.tanHalfFovY)) * 0.5 * c.height;
        t = glm::length(v);
        return std::isfinite(px) && std::isfinite(py);
    }

    void disc(double cx, double cy, double radius, double t, const glm::dvec3& rgb) {
        const double bias = 2.0 * m_s.camera.pixelFootprint(t);
        const int x0 = int(std::floor(cx - radius)), x1 = int(std::ceil(cx + radius));
        const int y0 = int(std::floor(cy - radius)), y1 = int(std::ceil(cy + radius));
        for (int y = std::max(0, y0); y <= std::min(int(m_out.height) - 1, y1); ++y)
            for (int x = std::max(0, x0); x <= std::min(int(m_out.width) - 1, x1); ++x) {
                const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
                if (dx * dx + dy * dy > radius * radius) continue;
                const std::size_t p = std::size_t(y) * m_out.width + x;
                const float d = float(std::max(0.0, t - bias));
                if (d >= m_out.depth[p]) continue;
                m_out.depth[p] = d;
                m_out.rgba[4 * p] = d;
                for (int k = 0; k < 3; ++k) m_out.rgba[4 * p + 1 + k] = float(rgb[k]);
            }
    }

    void point(const glm::dvec3& p, double radius, const glm::dvec3& rgb) {
        double px, py, t;
        if (project(p, px, py, t)) disc(px, py, radius, t, rgb);
    }

    void segment(const glm::dvec3& a, const glm::dvec3& b, double width, const glm::dvec3& rgb) {
        double ax, ay, at, bx, by, bt;
        const bool pa = project(a, ax, ay, at), pb = project(b, bx, by, bt);
        if (!pa && !pb) return;
        // Half-pixel steps along the longer screen extent (a point behind the eye: split).
        const double len = pa && pb ? std::max(std::abs(bx - ax), std::abs(by - ay)) : 0.0;
        if (!(pa && pb) || len > 4.0 * (m_out.width + m_out.height)) {
            if (glm::length(b - a) < 1e-6 * (1.0 + glm::length(a - m_s.camera.eye))) return;
            const glm::dvec3 mid = 0.5 * (a + b);
            segment(a, mid, width, rgb);
            segment(mid, b, width, rgb);
            return;
        }
        const int steps = std::max(1, int(std::ceil(2.0 * len)));
        for (int k = 0; k <= steps; ++k) point(a + (b - a) * (double(k) / steps), 0.5 * width, rgb);
    }

  private:
    const Scene& m_s;
    VectorOverlay& m_out;
};
} // namespace

VectorOverlay rasteriseVectors(const std::vector<VectorLayer>& layers, const Scene& scene) {
    VectorOverlay out;
    out.width = scene.camera.width;
    out.height = scene.camera.height;
    const std::size_t n = std::size_t(out.width) * out.height;
    const float inf = std::numeric_limits<float>::infinity();
    out.depth.assign(n, inf);
    out.rgba.assign(4 * n, 0.0f);
    for (std::size_t p = 0; p < n; ++p) out.rgba[4 * p] = inf;
    Rasteriser r(scene, out);
    for (const auto& layer : layers) {
        const glm::dvec3 rgb = glm::dvec3(layer.colour.r, layer.colour.g, layer.colour.b) / 255.0;
        for (const auto& line : layer.lines)
            for (std::size_t k = 0; k + 1 < line.size(); ++k)
                r.segment(scene.toLocal(line[k]), scene.toLocal(line[k + 1]), layer.lineWidthPx, rgb);
        for (const auto& p : layer.points) r.point(scene.toLocal(p), layer.pointRadiusPx, rgb);
    }
    return out;
}

} // namespace strata::render
