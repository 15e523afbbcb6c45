#pragma once
/// @file Camera.hpp
/// @brief A pinhole camera in a scene's local coordinates (metres from the grid's south-west
/// corner and z_base, heights exaggerated): rays through pixel centres.

#include <glm/vec3.hpp>

#include <cstdint>

namespace strata::render {

/// A perspective camera. Pixel (0, 0) is the top-left pixel; rows go down.
struct Camera {
    glm::dvec3 eye{0.0};             ///< eye position, local metres
    glm::dvec3 forward{0.0, 0.0, -1.0}; ///< unit viewing direction
    glm::dvec3 right{1.0, 0.0, 0.0}; ///< unit image x direction
    glm::dvec3 up{0.0, 1.0, 0.0};    ///< unit image y direction (up on screen)
    double tanHalfFovY = 0.26795;    ///< tan of half the vertical field of view
    std::uint32_t width = 1;         ///< image width, pixels
    std::uint32_t height = 1;        ///< image height, pixels

    /// tan of half the horizontal field of view.
    double tanHalfFovX() const { return tanHalfFovY * double(width) / double(height); }
    /// Unit direction of the ray through image point (px, py) in pixels (pixel centres at +0.5).
    glm::dvec3 rayDirection(double px, double py) const;
    /// Width of one pixel at `distance` metres in front of the eye, local metres.
    double pixelFootprint(double distance) const {
        return 2.0 * tanHalfFovY * distance / double(height);
    }
};

/// A camera at `eye` looking at `target`, `worldUp` kept up on screen where possible.
Camera lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& worldUp,
              double fovYDeg, std::uint32_t width, std::uint32_t height);

/// The smallest distance from `target` along -forward at which every corner of the box
/// [lo, hi] lies inside the camera's view (the camera's orientation and field of view are
/// used, its eye is not), plus `margin` (share, e.g. 0.05 = 5 %).
double framingDistance(const Camera& camera, const glm::dvec3& target, const glm::dvec3& lo,
                       const glm::dvec3& hi, double margin);

} // namespace strata::render
