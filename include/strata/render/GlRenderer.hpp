#pragma once
/// @file GlRenderer.hpp
/// @brief The OpenGL ray caster, off screen through OSMesa (Mesa's llvmpipe: no GPU, no
/// display). Stacks live in shader storage buffers (thesis 7.2.2, approach 5-SSBO): per-cell
/// offsets, materials packed two per word and heights as 32-bit floats above z_base, one
/// buffer per tile. Only the buffers and shader features a scene uses are created and
/// compiled (shader variants by defines).

#include "strata/core/StackGrid.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/Image.hpp"
#include "strata/render/Scene.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace strata::render {

/// What the last frame used and how long it took.
struct GlFrameStats {
    std::vector<std::string> defines;    ///< defines of the ray-pass variant, sorted
    std::vector<std::string> buffers;    ///< names of the storage buffers created, e.g. "cell_top"
    std::uint64_t bufferBytes = 0;       ///< bytes of every storage buffer and texture allocated
    unsigned tiles = 0;                  ///< tile buffers of the model (0 for a QuadStack)
    double uploadMs = 0.0;               ///< model upload (0 when the model was already there)
    double compileMs = 0.0;              ///< shader compilation (0 when the variant was cached)
    double rayPassMs = 0.0;              ///< ray pass, finished (glFinish)
    double composeMs = 0.0;              ///< shading + compose pass, finished
    double readbackMs = 0.0;             ///< reading the image and depth back
};

/// An OSMesa core-profile context and the renderer's GL objects. One per thread.
class GlRenderer {
  public:
    /// Create the context: the highest core profile available (4.5 on Debian 12). `threads`
    /// sets llvmpipe's LP_NUM_THREADS (0 = all cores) unless the environment sets it; Mesa
    /// reads it once per process. Throws UnsupportedError when no context of at least 4.3
    /// (shader storage buffers) can be made, naming the version found.
    explicit GlRenderer(unsigned threads = 0);
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    /// GL_VERSION of the context, e.g. "4.5 (Core Profile) Mesa 22.3.6".
    std::string version() const;
    /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string rendererName() const;
    /// Largest shader storage block, bytes.
    std::uint64_t maxStorageBlockBytes() const;

    /// Render `scene` of `grid`. The model's buffers are kept between calls and reused while
    /// the model's content is the same (a hash of its arrays); the cell flags are uploaded
    /// only for borehole display. Throws
    /// UnsupportedError for a model whose tiles need more storage buffers than a fragment
    /// shader may bind (render it with the CPU renderer) and for GL failures (with GL's
    /// message: shader log, framebuffer status, out of memory).
    RenderedImage render(const StackGrid& grid, const Scene& scene);

    /// Ray cast a QuadStack as it is (thesis 7.3), with its bounds: the tree, entries and
    /// compressed heightfields in storage buffers, decoded by the shader; the image is the one
    /// of its stacks. Kept between calls as the stacks are. Exact mode only: UnsupportedError
    /// for a stepped scene, for a part larger than the largest storage buffer, and as above.
    RenderedImage render(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                         const Scene& scene);

    /// Cap the intervals per tile buffer below what the largest storage block holds (0 = no
    /// cap); only so tests can exercise tiling on small models. Takes effect at the next upload.
    void limitTileIntervals(std::uint64_t intervals);

    /// Statistics of the last render().
    const GlFrameStats& stats() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace strata::render
