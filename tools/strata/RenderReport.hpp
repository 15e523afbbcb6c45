#pragma once
// `strata render --report`: error against run time of the sampling modes, against the CPU
// reference renderer's exact image.

#include "Streams.hpp"

#include "strata/core/StackGrid.hpp"
#include "strata/render/RenderOptions.hpp"

#include <optional>
#include <string>

namespace strata::render {
class GlRenderer;
}

namespace strata::cli {

/// Render `grid` under `options` with the CPU reference (exact), then with `gl` (or the CPU
/// renderer when null) in exact mode and in stepped mode at step rates 0.5, 1, 2 and 4; print a
/// table of time, millions of rays per second and error (RMSE, PSNR, share of pixels off by
/// more than 2/255) to `s.out`, and the same as JSON to `jsonPath` if given.
void renderReport(const StackGrid& grid, const render::RenderOptions& options,
                  render::GlRenderer* gl, unsigned threads, const Streams& s,
                  const std::optional<std::string>& jsonPath);

} // namespace strata::cli
