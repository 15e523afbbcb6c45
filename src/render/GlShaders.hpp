#pragma once
// Private to render: GLSL sources of the two passes, assembled per scene variant.

#include <string>
#include <vector>

namespace strata::render::detail {

/// Largest number of cutting planes a shader variant takes.
inline constexpr int kMaxPlanes = 8;

/// The full-screen triangle vertex shader.
std::string fullScreenVertexShader();

/// The ray pass: exact or stepped traversal of `tileCount` tile buffers into colour + depth.
std::string rayPassShader(const std::vector<std::string>& defines, unsigned tileCount);

/// A scene's defines with the QuadStack ray pass's own (STRATA_QUADSTACK), sorted.
std::vector<std::string> quadStackDefines(std::vector<std::string> defines);

/// The ray pass of a QuadStack read as it is (exact mode; defines from quadStackDefines) whose
/// heightfields have blocks of `blockSize` values a side.
std::string quadStackRayPassShader(std::vector<std::string> defines, unsigned blockSize);

/// The compose pass: deferred shading (with STRATA_SHADING; normals from `kernelRadius`
/// pixels either side) over the background.
std::string composePassShader(const std::vector<std::string>& defines, unsigned kernelRadius);

} // namespace strata::render::detail
