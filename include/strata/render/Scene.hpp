#pragma once
/// @file Scene.hpp
/// @brief RenderOptions resolved against one model: local coordinates (metres from the grid's
/// south-west corner and from z_base, heights times the exaggeration), the camera, per-material
/// extinction, cutting planes, and the list of features the scene uses, so that renderers
/// create and compile only those.

#include "strata/core/StackGrid.hpp"
#include "strata/quadstack/QuadStack.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/Camera.hpp"
#include "strata/render/RenderOptions.hpp"

#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace strata::render {

/// A cutting plane in local coordinates: points with dot(p - point, normal) > 0 are removed.
struct LocalPlane {
    glm::dvec3 point{0.0};  ///< a point on the plane, local metres
    glm::dvec3 normal{0.0}; ///< unit normal in local (exaggerated) space
};

/// How a material is composited.
struct MaterialShade {
    glm::dvec3 rgb{0.0};   ///< linear 0..1 colour (sRGB values / 255, not linearised)
    double sigma = 0.0;    ///< extinction per metre of real path; +inf = opaque, 0 = invisible
};

/// A draped image resolved for rendering: its grid in local coordinates and its colours
/// per channel, NaN where the image has no data (for core's bilinear sampler).
struct SceneDrape {
    Grid2D grid;                     ///< pixel footprints, local coordinates, row 0 south
    std::vector<double> r, g, b;     ///< 0..1 per pixel, NaN = no data
    std::vector<std::uint8_t> rgba;  ///< premultiplied RGBA8, row 0 south (GL texture)
    double blend = 1.0;              ///< share of the image in the top colour
};

/// The vector layers rasterised for this camera: per pixel the distance to the nearest point
/// or line and its colour (the same buffer for both renderers, so they draw the same pixels).
struct VectorOverlay {
    std::uint32_t width = 0, height = 0; ///< pixels
    std::vector<float> depth;            ///< per pixel, distance from the eye, local metres; +inf
    std::vector<float> rgba;             ///< 4 per pixel: depth again, then r, g, b in 0..1
};

/// Rasterise `layers` (map coordinates) for `scene`'s camera: discs for points, lines of the
/// layer's width sampled every half pixel, the nearest one kept per pixel, pulled towards the
/// eye by two pixel footprints so that lines on a surface are not hidden by it.
VectorOverlay rasteriseVectors(const std::vector<VectorLayer>& layers, const struct Scene& scene);

/// The optional features a scene uses (each one a shader define in the GL renderer).
struct SceneFeatures {
    bool sections = false;    ///< at least one cutting plane
    bool boreholes = false;   ///< borehole display (needs the cell flags)
    bool translucent = false; ///< some visible material is not opaque
    bool stepped = false;     ///< stepped sampling instead of exact
    bool shading = false;     ///< deferred shading pass
    bool smoothNormals = false; ///< its normals from the whole window
    bool drape = false;       ///< an image draped on the top surface
    bool cutaway = false;     ///< a camera-enclosing cut-away box
    bool vectors = false;     ///< vector layers
    /// The shader defines of these features, e.g. {"STRATA_SECTIONS", "STRATA_SHADING"}.
    std::vector<std::string> defines() const;
};

/// A scene ready to render.
struct Scene {
    double x0 = 0.0, y0 = 0.0;     ///< map coordinates of the local origin (grid's south-west)
    double zBase = 0.0;            ///< height of local z = 0, metres above the datum
    double zScale = 1.0;           ///< vertical exaggeration
    double dx = 1.0, dy = 1.0;     ///< cell size, metres
    std::uint32_t nx = 0, ny = 0;  ///< grid size, cells
    glm::dvec3 boxLo{0.0};         ///< model box, local metres (z exaggerated)
    glm::dvec3 boxHi{0.0};         ///< model box, local metres
    Camera camera;                 ///< the camera, local coordinates
    std::vector<MaterialShade> shades; ///< per material id
    std::vector<LocalPlane> planes;    ///< cutting planes
    double contextOpacity = 0.0;   ///< borehole display: opacity factor of unflagged cells
    std::shared_ptr<const SceneDrape> drape; ///< the draped image, if any
    std::shared_ptr<const VectorOverlay> vectors; ///< the rasterised vector layers, if any
    glm::dvec3 cutawayHalf{0.0};   ///< half size of the cut-away box around the eye, local
    double stepLength = 0.5;       ///< stepped mode: step along the ray, local metres
    std::uint32_t kernel = 5;      ///< normal-estimation kernel size, odd
    bool smoothNormals = false;    ///< normals from the whole k x k window
    double ambient = 0.4;          ///< i_a
    double diffuse = 0.6;          ///< i_d k_d
    glm::dvec3 light{0.0, 0.0, 1.0}; ///< unit direction towards the light, local
    glm::dvec3 background{1.0};    ///< background colour, 0..1
    bool transparentBackground = false; ///< background alpha 0
    SceneFeatures features;        ///< what the scene uses

    /// Map coordinates -> local coordinates.
    glm::dvec3 toLocal(const Point3& p) const {
        return {p.x - x0, p.y - y0, (p.z - zBase) * zScale};
    }
    /// Local coordinates -> map coordinates.
    Point3 toMap(const glm::dvec3& p) const {
        return {p.x + x0, p.y + y0, p.z / zScale + zBase};
    }
};

/// Opacity share at or above which a ray stops (what is left behind cannot change a pixel by
/// more than a quarter of one 8-bit step).
inline constexpr double kOpaqueAlpha = 0.999;

/// What makeScene reads of a model.
struct SceneModel {
    const Grid2D& grid;                     ///< horizontal grid
    double zBase = 0.0;                     ///< base height, metres above the datum
    const MaterialTable& materials;         ///< the materials (colours, names for options)
    std::span<const std::uint8_t> cellFlags; ///< per-cell flags (borehole display), may be empty
    float maxTop = 0.0f;                    ///< highest top, metres above z_base
};

/// Resolve `options` for a model; throws as the overload below.
Scene makeScene(const SceneModel& model, const RenderOptions& options);
/// Resolve `options` for a QuadStack (its highest top read from its heightfields).
Scene makeScene(const quadstack::QuadStack& qs, const RenderOptions& options);
/// Resolve `options` for a QuadStack whose ray bounds are built (the highest top is theirs,
/// so the heightfields are not decoded again).
Scene makeScene(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                const RenderOptions& options);
/// Resolve `options` for `grid`. Throws ValueError for an
/// empty grid, a non-positive or non-finite exaggeration, image size or step rate, a kernel
/// that is even or outside 3 .. 15, a cutting plane with a zero normal, borehole display on a
/// model without borehole cells, an explicit eye without a target, a drape without pixels
/// or a blend outside 0 .. 1, or a cut-away box without a positive size.
Scene makeScene(const StackGrid& grid, const RenderOptions& options);

} // namespace strata::render
