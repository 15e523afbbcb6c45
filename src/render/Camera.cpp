#include "strata/render/Camera.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strata::render {

glm::dvec3 Camera::rayDirection(double px, double py) const {
    const double sx = (2.0 * px / double(width) - 1.0) * tanHalfFovX();
    const double sy = (1.0 - 2.0 * py / double(height)) * tanHalfFovY;
    return glm::normalize(forward + sx * right + sy * up);
}

Camera lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& worldUp,
              double fovYDeg, std::uint32_t width, std::uint32_t height) {
    Camera c;
    c.eye = eye;
    c.forward = glm::normalize(target - eye);
    glm::dvec3 r = glm::cross(c.forward, worldUp);
    // Looking along worldUp: keep north up on screen instead.
    if (glm::length(r) < 1e-9) r = glm::cross(c.forward, glm::dvec3(0.0, 1.0, 0.0));
    c.right = glm::normalize(r);
    c.up = glm::cross(c.right, c.forward);
    c.tanHalfFovY = std::tan(fovYDeg * std::numbers::pi / 360.0);
    c.width = width;
    c.height = height;
    return c;
}

double framingDistance(const Camera& camera, const glm::dvec3& target, const glm::dvec3& lo,
                       const glm::dvec3& hi, double margin) {
    const double tx = camera.tanHalfFovX(), ty = camera.tanHalfFovY;
    double d = 0.0;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 c{(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
        const glm::dvec3 v = c - target;
        const double along = glm::dot(v, camera.forward);
        d = std::max({d, std::abs(glm::dot(v, camera.right)) / tx - along,
                      std::abs(glm::dot(v, camera.up)) / ty - along, -along});
    }
    return d * (1.0 + margin);
}

} // namespace strata::render
