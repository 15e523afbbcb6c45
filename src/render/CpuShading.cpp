// Deferred shading on the CPU (thesis 7.2.1): normals from the depth buffer, Lambert lighting.
// Mirrors the shading pass of GlShaders.cpp; keep the two in step.

#include "strata/render/CpuRenderer.hpp"

#include <glm/geometric.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>

namespace strata::render {

namespace {
std::uint8_t toByte(double v) {
    return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

// The surface normal at pixel (x, y): the gradients of position along image x and y over the
// k x k window, estimated from its central row and column (least squares along each axis:
// 4 (k - 1) / 2 depth reads instead of k^2, and the same normals on planes), or with smoothing
// from every pixel of the window, crossed.
// Neighbours farther in depth than a steep surface could be (12 pixel footprints per pixel
// of offset) belong to another surface and are left out, so silhouettes keep sharp normals.
glm::dvec3 normalAt(const RayBuffers& rays, const std::vector<glm::dvec3>& pos,
                    const Scene& s, int x, int y) {
    const int w = int(rays.width), h = int(rays.height), r = int(s.kernel / 2);
    const std::size_t c = std::size_t(y) * w + x;
    const double tc = rays.depth[c];
    const double limit = 12.0 * s.camera.pixelFootprint(tc);
    const auto tap = [&](int ox, int oy, int k, glm::dvec3& g) {
        const int xx = x + ox * k, yy = y + oy * k;
        if (xx < 0 || yy < 0 || xx >= w || yy >= h) return;
        const std::size_t n = std::size_t(yy) * w + xx;
        const double tn = rays.depth[n];
        if (!std::isfinite(tn) || std::abs(tn - tc) > limit * std::abs(k)) return;
        g += double(k) * (pos[n] - pos[c]);
    };
    glm::dvec3 gx{0.0}, gy{0.0};
    if (s.smoothNormals) {
        // Every pixel of the window, each weighted by its offset along both axes.
        for (int oy = -r; oy <= r; ++oy)
            for (int ox = -r; ox <= r; ++ox) {
                const int xx = x + ox, yy = y + oy;
                if ((ox == 0 && oy == 0) || xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                const std::size_t n = std::size_t(yy) * w + xx;
                const double tn = rays.depth[n];
                if (!std::isfinite(tn) ||
                    std::abs(tn - tc) > limit * std::max(std::abs(ox), std::abs(oy)))
                    continue;
                gx += double(ox) * (pos[n] - pos[c]);
                gy += double(oy) * (pos[n] - pos[c]);
            }
    } else {
        for (int k = 1; k <= r; ++k) {
            tap(1, 0, k, gx);
            tap(1, 0, -k, gx);
            tap(0, 1, k, gy);
            tap(0, 1, -k, gy);
        }
    }
    const glm::dvec3 dir = s.camera.rayDirection(x + 0.5, y + 0.5);
    glm::dvec3 nrm = glm::cross(gy, gx);
    const double len = glm::length(nrm);
    if (!(len > 1e-12 * std::max(1.0, tc * tc))) return -dir;
    nrm /= len;
    return glm::dot(nrm, dir) > 0.0 ? -nrm : nrm;
}
} // namespace

RenderedImage shadeCpu(const RayBuffers& rays, const Scene& s, unsigned threads) {
    RenderedImage out;
    out.width = rays.width;
    out.height = rays.height;
    out.depth = rays.depth;
    const std::size_t n = std::size_t(rays.width) * rays.height;
    out.rgba.resize(4 * n);
    const int nthreads = threads ? int(threads) : omp_get_max_threads();
    std::vector<glm::dvec3> pos;
    if (s.features.shading) {
        pos.resize(n);
#pragma omp parallel for num_threads(nthreads)
        for (std::int64_t y = 0; y < std::int64_t(rays.height); ++y)
            for (std::uint32_t x = 0; x < rays.width; ++x) {
                const std::size_t p = std::size_t(y) * rays.width + x;
                const double t = rays.depth[p];
                pos[p] = std::isfinite(t)
                             ? s.camera.eye + s.camera.rayDirection(x + 0.5, double(y) + 0.5) * t
                             : glm::dvec3(0.0);
            }
    }
#pragma omp parallel for num_threads(nthreads)
    for (std::int64_t y = 0; y < std::int64_t(rays.height); ++y)
        for (std::uint32_t x = 0; x < rays.width; ++x) {
            const std::size_t p = std::size_t(y) * rays.width + x;
            const double a = rays.rgba[4 * p + 3];
            glm::dvec3 c{rays.rgba[4 * p], rays.rgba[4 * p + 1], rays.rgba[4 * p + 2]};
            if (s.features.shading && std::isfinite(rays.depth[p])) {
                const auto nrm = normalAt(rays, pos, s, int(x), int(y));
                c *= s.ambient + s.diffuse * std::max(0.0, glm::dot(nrm, s.light));
            }
            double alpha = 1.0;
            if (s.transparentBackground) {
                alpha = a; // PNG alpha is straight, not premultiplied
                c = a > 0.0 ? c / a : glm::dvec3(0.0);
            } else {
                c += (1.0 - a) * s.background;
            }
            out.rgba[4 * p + 0] = toByte(c.r);
            out.rgba[4 * p + 1] = toByte(c.g);
            out.rgba[4 * p + 2] = toByte(c.b);
            out.rgba[4 * p + 3] = toByte(alpha);
        }
    return out;
}

} // namespace strata::render
