#pragma once
/// @file RenderOptions.hpp
/// @brief What a preview image shows: camera, vertical exaggeration, material styles,
/// cutting planes, borehole display, sampling mode and shading, in map terms (SRS units and
/// metres), before they are resolved into a Scene.

#include "strata/core/MaterialTable.hpp"
#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace strata::render {

/// The named views of `strata render --view`.
enum class ViewPreset {
    Oblique, ///< from the south-west, 35 degrees above the horizon
    Top,     ///< straight down, north up
    North,   ///< from the north, horizontal
    South,   ///< from the south, horizontal
    East,    ///< from the east, horizontal
    West,    ///< from the west, horizontal
    Below,   ///< straight up from below, north up
};

/// Where the camera is. Azimuth and elevation give the direction from the target to the
/// camera; the distance defaults to the closest one that frames the whole model.
struct CameraSpec {
    double azimuthDeg = 225.0;        ///< compass bearing of the camera from the target, degrees
    double elevationDeg = 35.0;       ///< angle above the horizon, degrees, -90 .. 90
    std::optional<double> distanceM;  ///< eye to target, metres of the exaggerated scene
    std::optional<Point3> eye;        ///< explicit eye in map coordinates (with `target`)
    std::optional<Point3> target;     ///< explicit look-at point, map coordinates; default the
                                      ///< centre of the model's box
    double fovDeg = 30.0;             ///< vertical field of view, degrees
    std::uint32_t width = 1056;       ///< image width, pixels (the thesis viewport)
    std::uint32_t height = 884;       ///< image height, pixels
};

/// The camera direction of a named view.
CameraSpec viewPreset(ViewPreset view);

/// A cutting plane: a point and a normal in map coordinates; the half-space the normal points
/// into is cut away.
struct CutPlane {
    Point3 point;  ///< a point on the plane, map coordinates
    Point3 normal; ///< normal (need not be unit length), map axes; points to the removed side
};

/// A vertical cutting plane through two map points: looking from the first to the second,
/// what lies to the left is cut away.
CutPlane verticalSection(double x1, double y1, double x2, double y2);

/// How rays sample the stacks.
enum class SamplingMode {
    Exact,   ///< cell by cell, interval boundaries crossed analytically (no step, no missed layer)
    Stepped, ///< fixed-step marching (the thesis's method), `stepRate` samples per half cell
};

/// The deferred shading pass (thesis 7.2.1, equation 7.1).
struct ShadingOptions {
    bool enabled = true;      ///< false: flat material colours (for tests and colour picking)
    std::uint32_t kernel = 0; ///< odd normal-estimation kernel size k (k x k pixels); 0 = adaptive
                              ///< 5 .. 9 from the size of a cell on screen
    bool smooth = false;      ///< normals from every pixel of the k x k window (smoother, k^2
                              ///< reads) instead of its central row and column
    double ambient = 0.4;     ///< i_a, ambient intensity
    double diffuse = 0.6;     ///< i_d k_d, diffuse intensity
};

/// How one material is drawn.
struct MaterialStyle {
    Rgb colour;                   ///< display colour
    double opacityPerMetre = 1.0; ///< share of light stopped by one metre of the material, 0 .. 1;
                                  ///< 1 = opaque, 0 = hidden
};

/// An image draped on the model's top surface (an orthophoto, a map), north up, in the
/// model's SRS.
struct DrapeImage {
    Grid2D grid;                    ///< pixel footprints: origin, pixel size, size; row 0 south
    std::vector<std::uint8_t> rgba; ///< 4 bytes per pixel, row 0 south; alpha 0 = no data
};

/// Points and polylines drawn with the volume, hidden by what is opaque in front of them and
/// attenuated by what is translucent (wells, sewer lines; thesis 7.2.4).
struct VectorLayer {
    std::vector<Point3> points;              ///< map coordinates
    std::vector<std::vector<Point3>> lines;  ///< polylines, map coordinates
    Rgb colour{200, 0, 0};                   ///< drawing colour
    double pointRadiusPx = 3.0;              ///< radius of a point's disc, pixels
    double lineWidthPx = 2.0;                ///< width of a line, pixels
};

/// Everything about a preview image except the model.
struct RenderOptions {
    CameraSpec camera;                          ///< camera and image size
    double zScale = 1.0;                        ///< vertical exaggeration, > 0
    std::map<MaterialId, double> opacity;       ///< per-material opacity per metre overrides
    std::vector<MaterialId> hidden;             ///< materials not drawn at all
    std::vector<CutPlane> sections;             ///< cutting planes, all applied
    bool boreholes = false;                     ///< draw borehole cells (cell flag) as columns
    double contextOpacity = 0.0;                ///< with `boreholes`: opacity factor of the other
                                                ///< cells, 0 = hidden
    SamplingMode mode = SamplingMode::Exact;    ///< exact or stepped
    double stepRate = 1.0;                      ///< stepped: 1 = Nyquist (two samples per cell)
    ShadingOptions shading;                     ///< deferred shading
    std::optional<DrapeImage> drape;            ///< image on the top surface, if any
    std::vector<VectorLayer> vectors;           ///< points and polylines, if any
    double drapeBlend = 1.0;                    ///< share of the image in the top colour, 0 .. 1
    /// Size of a box centred on the eye whose content is cut away (thesis 7.2.4), metres
    /// along x, y and z (z in real metres, before exaggeration); none if unset.
    std::optional<Point3> cutawayBox;
    Rgb background{255, 255, 255};              ///< colour behind the model
    bool transparentBackground = false;         ///< background alpha 0 instead of the colour
};

/// The style of every material of `materials` under `options`: table colour or the documented
/// palette (io::materialDisplayColour), opacity 1 unless overridden, hidden ones 0, unknown 0.
std::vector<MaterialStyle> materialStyles(const MaterialTable& materials,
                                          const RenderOptions& options);

} // namespace strata::render
