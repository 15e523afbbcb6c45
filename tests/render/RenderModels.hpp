#pragma once
// Small stack models for the renderer tests, built directly (no files), with distinct
// material colours so that unshaded pixels name their material.

#include "strata/core/StackGrid.hpp"
#include "strata/core/StackUpload.hpp"
#include "strata/render/Image.hpp"
#include "strata/render/Scene.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace strata::test {

/// Colour of material id m (1-based) in these models.
Rgb modelColour(MaterialId m);

/// A material table of `count` materials named m1, m2, ... coloured by modelColour.
MaterialTable colouredMaterials(std::size_t count);

/// One interval of a column: material and thickness in metres.
struct Layer {
    MaterialId material;
    double thickness;
};

/// A grid whose column (i, j) holds `column(i, j)` (bottom first).
StackGrid columnsModel(std::uint32_t nx, std::uint32_t ny, double dx, double x0, double y0,
                       double zBase, std::size_t materialCount,
                       const std::function<std::vector<Layer>(std::uint32_t, std::uint32_t)>& column);

/// A folded three-material model: thickness varies across the grid like gentle folds.
StackGrid foldedModel(std::uint32_t nx = 24, std::uint32_t ny = 18);

/// Options of a 160 x 120 image at vertical exaggeration `zScale`, all else default.
render::RenderOptions smallImage(double zScale);

/// Share of the image's pixels that are not the white background, 0..1.
double drawnShare(const render::RenderedImage& img);

/// A named scene for comparing two ways of rendering one model.
struct NamedScene {
    std::string name;                ///< what the scene shows, for failure messages
    render::RenderOptions options;   ///< 160 x 120 pixels
};

/// A layered model with lenses (40 x 30 cells, 7 formations, 4 lenses) and the scenes the
/// QuadStack renderers are checked on: oblique, low from the south-west, translucent
/// layers, a section.
StackGrid quadStackTestModel();
std::vector<NamedScene> quadStackTestScenes(const StackGrid& g);

/// Render `options` of `grid` with the CPU reference (2 threads); the scene it used goes to
/// `sceneOut` if given.
render::RenderedImage renderOnCpu(const StackGrid& grid, const render::RenderOptions& options,
                                  render::Scene* sceneOut = nullptr);

/// The pixel (x, y) of an image as a colour.
Rgb pixelAt(const render::RenderedImage& img, std::uint32_t x, std::uint32_t y);

/// Pixels of the image equal to colour c.
std::size_t countColour(const render::RenderedImage& img, Rgb c);

/// The map point a pixel's depth puts it at, moved `inside` metres further along the ray.
Point3 hitPoint(const render::Scene& scene, const render::RenderedImage& img, std::uint32_t x,
                std::uint32_t y, double inside);

} // namespace strata::test
