#include "render/RenderModels.hpp"

#include "strata/core/StackGridBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "support/SyntheticModel.hpp"

#include <cmath>

namespace strata::test {

Rgb modelColour(MaterialId m) {
    static const Rgb colours[] = {{230, 25, 75},  {60, 180, 75},  {0, 130, 200}, {245, 130, 48},
                                  {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {128, 128, 0}};
    return colours[(m - 1) % 8];
}

MaterialTable colouredMaterials(std::size_t count) {
    MaterialTable t;
    for (std::size_t m = 1; m <= count; ++m)
        t.add({"m" + std::to_string(m), std::to_string(m), modelColour(MaterialId(m))});
    return t;
}

StackGrid columnsModel(std::uint32_t nx, std::uint32_t ny, double dx, double x0, double y0,
                       double zBase, std::size_t materialCount,
                       const std::function<std::vector<Layer>(std::uint32_t, std::uint32_t)>& column) {
    Grid2D g;
    g.x0 = x0;
    g.y0 = y0;
    g.dx = g.dy = dx;
    g.nx = nx;
    g.ny = ny;
    StackGridBuilder b(g, zBase, colouredMaterials(materialCount));
    for (std::uint32_t j = 0; j < ny; ++j)
        for (std::uint32_t i = 0; i < nx; ++i) {
            std::vector<MaterialId> m;
            std::vector<float> t;
            double z = 0.0;
            for (const auto& l : column(i, j)) {
                z += l.thickness;
                m.push_back(l.material);
                t.push_back(float(z));
            }
            b.appendStack(m, t);
        }
    return b.finish();
}

StackGrid foldedModel(std::uint32_t nx, std::uint32_t ny) {
    return columnsModel(nx, ny, 50.0, 120000.0, 480000.0, -40.0, 3, [](std::uint32_t i, std::uint32_t j) {
        const double a = 6.0 + 4.0 * std::sin(0.35 * i) * std::cos(0.25 * j);
        const double b = 5.0 + 3.0 * std::cos(0.3 * (i + j));
        const double c = 3.0 + 0.15 * i;
        return std::vector<Layer>{{1, a}, {2, b}, {3, c}};
    });
}

render::RenderedImage renderOnCpu(const StackGrid& grid, const render::RenderOptions& options,
                                  render::Scene* sceneOut) {
    const auto up = makeStackUpload(grid);
    const auto scene = render::makeScene(grid, options);
    if (sceneOut) *sceneOut = scene;
    return render::renderCpu(grid, up, scene, 2);
}

Rgb pixelAt(const render::RenderedImage& img, std::uint32_t x, std::uint32_t y) {
    const auto* p = &img.rgba[4 * (std::size_t(y) * img.width + x)];
    return {p[0], p[1], p[2]};
}

std::size_t countColour(const render::RenderedImage& img, Rgb c) {
    std::size_t n = 0;
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) n += pixelAt(img, x, y) == c;
    return n;
}

Point3 hitPoint(const render::Scene& scene, const render::RenderedImage& img, std::uint32_t x,
                std::uint32_t y, double inside) {
    const double t = img.depth[std::size_t(y) * img.width + x];
    const auto d = scene.camera.rayDirection(x + 0.5, y + 0.5);
    return scene.toMap(scene.camera.eye + d * (t + inside));
}

render::RenderOptions smallImage(double zScale) {
    render::RenderOptions o;
    o.camera.width = 160;
    o.camera.height = 120;
    o.zScale = zScale;
    return o;
}

double drawnShare(const render::RenderedImage& img) {
    std::size_t drawn = 0;
    for (std::size_t p = 0; p < img.rgba.size(); p += 4)
        drawn += img.rgba[p] != 255 || img.rgba[p + 1] != 255 || img.rgba[p + 2] != 255;
    return img.rgba.empty() ? 0.0 : double(drawn) / double(img.rgba.size() / 4);
}

StackGrid quadStackTestModel() {
    LayeredSpec spec;
    spec.nx = 40, spec.ny = 30, spec.nz = 60, spec.layers = 7, spec.lenses = 4;
    return buildStacks(makeLayeredVolume(spec));
}

std::vector<NamedScene> quadStackTestScenes(const StackGrid& g) {
    auto o = smallImage(20.0);
    std::vector<NamedScene> scenes{{"oblique, opaque", o}};
    o.camera.azimuthDeg = 200;
    o.camera.elevationDeg = 15;
    scenes.push_back({"low, from the south-west", o});
    o.opacity = {{2, 0.05}, {3, 0.2}};
    scenes.push_back({"translucent layers", o});
    o.opacity.clear();
    o.sections.push_back({{g.grid().x0 + 1800, g.grid().y0 + 1500, 0}, {1, 0.3, 0}});
    scenes.push_back({"a section", o});
    return scenes;
}

} // namespace strata::test
