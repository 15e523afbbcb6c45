#pragma once
/// @file CpuRenderer.hpp
/// @brief The CPU reference renderer: the exact traversal in double precision (a 2-D DDA over
/// the cells, interval boundaries crossed analytically, Beer-Lambert compositing per
/// constant-material segment), the stepped traversal for comparison, and deferred shading.
/// The tests' ground truth and the renderer for machines without OpenGL.

#include "strata/core/StackGrid.hpp"
#include "strata/core/StackUpload.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/Image.hpp"
#include "strata/render/Scene.hpp"

namespace strata::render {

/// Cast one ray per pixel centre (all threads when `threads` is 0).
RayBuffers castRaysCpu(const StackGrid& grid, const StackUpload& upload, const Scene& scene,
                       unsigned threads = 0);

/// Cast one ray per pixel centre through a QuadStack directly (thesis 7.3): the quadtree,
/// then whole intervals between their bounds, then the heightfields cell by cell; the image
/// is the one of its stacks. Exact mode only (UnsupportedError for a stepped scene).
RayBuffers castRaysCpu(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                       const Scene& scene, unsigned threads = 0);
/// Deferred shading of the ray pass (thesis 7.2.1): per pixel, the surface normal from the
/// positions of the k x k neighbours that the depth buffer puts on the same surface, then
/// I = i_a + i_d max(0, L . N) (equation 7.1) times the composited colour, over the background.
/// Without shading in the scene, the composited colours over the background.
RenderedImage shadeCpu(const RayBuffers& rays, const Scene& scene, unsigned threads = 0);

/// castRaysCpu then shadeCpu.
RenderedImage renderCpu(const StackGrid& grid, const StackUpload& upload, const Scene& scene,
                        unsigned threads = 0);

} // namespace strata::render
