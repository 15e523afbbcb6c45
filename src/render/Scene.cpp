#include "strata/render/Scene.hpp"

#include "strata/io/image/MaterialPng.hpp"
#include "strata/util/Error.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace strata::render {

std::vector<std::string> SceneFeatures::defines() const {
    std::vector<std::string> d;
    if (sections) d.emplace_back("STRATA_SECTIONS");
    if (boreholes) d.emplace_back("STRATA_BOREHOLES");
    if (translucent) d.emplace_back("STRATA_TRANSLUCENT");
    if (stepped) d.emplace_back("STRATA_STEPPED");
    if (drape) d.emplace_back("STRATA_DRAPE");
    if (cutaway) d.emplace_back("STRATA_CUTAWAY");
    if (vectors) d.emplace_back("STRATA_VECTORS");
    if (shading) d.emplace_back("STRATA_SHADING");
    if (smoothNormals) d.emplace_back("STRATA_SMOOTH_NORMALS");
    return d;
}

CameraSpec viewPreset(ViewPreset view) {
    CameraSpec c;
    switch (view) {
    case ViewPreset::Oblique: c.azimuthDeg = 225.0; c.elevationDeg = 35.0; break;
    case ViewPreset::Top: c.azimuthDeg = 180.0; c.elevationDeg = 90.0; break;
    case ViewPreset::North: c.azimuthDeg = 0.0; c.elevationDeg = 0.0; break;
    case ViewPreset::South: c.azimuthDeg = 180.0; c.elevationDeg = 0.0; break;
    case ViewPreset::East: c.azimuthDeg = 90.0; c.elevationDeg = 0.0; break;
    case ViewPreset::West: c.azimuthDeg = 270.0; c.elevationDeg = 0.0; break;
    case ViewPreset::Below: c.azimuthDeg = 180.0; c.elevationDeg = -90.0; break;
    }
    return c;
}

CutPlane verticalSection(double x1, double y1, double x2, double y2) {
    // The left of the direction (x2 - x1, y2 - y1) is (-(y2 - y1), x2 - x1).
    return {{x1, y1, 0.0}, {-(y2 - y1), x2 - x1, 0.0}};
}

std::vector<MaterialStyle> materialStyles(const MaterialTable& materials,
                                          const RenderOptions& options) {
    std::vector<MaterialStyle> styles(materials.size());
    for (std::size_t id = 0; id < materials.size(); ++id) {
        styles[id].colour = io::materialDisplayColour(materials, MaterialId(id));
        styles[id].opacityPerMetre = id == kUnknownMaterial ? 0.0 : 1.0;
    }
    for (const auto& [id, a] : options.opacity) {
        if (!materials.contains(id))
            throw ValueError("render: opacity for material id " + std::to_string(id) +
                             ", which the model does not have");
        if (!(a >= 0.0 && a <= 1.0))
            throw ValueError("render: opacity of '" + materials.at(id).name + "' is " +
                             std::to_string(a) + "; it must be in 0 .. 1 (per metre)");
        if (id != kUnknownMaterial) styles[id].opacityPerMetre = a;
    }
    for (auto id : options.hidden)
        if (materials.contains(id)) styles[id].opacityPerMetre = 0.0;
    return styles;
}

namespace {
void requirePositive(double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
        throw ValueError(std::string("render: ") + what + " must be a positive number, got " +
                         std::to_string(v));
}

std::shared_ptr<const SceneDrape> resolveDrape(const DrapeImage& image, double blend,
                                               const Scene& s) {
    const auto& g = image.grid;
    if (g.cellCount() == 0 || image.rgba.size() != 4 * g.cellCount())
        throw ValueError("render: the draped image has no pixels or the wrong number of bytes");
    if (!(blend >= 0.0 && blend <= 1.0))
        throw ValueError("render: the drape blend must be in 0 .. 1");
    auto d = std::make_shared<SceneDrape>();
    d->grid = g;
    d->grid.x0 = g.x0 - s.x0;
    d->grid.y0 = g.y0 - s.y0;
    d->blend = blend;
    const std::size_t n = g.cellCount();
    d->r.resize(n);
    d->g.resize(n);
    d->b.resize(n);
    d->rgba.resize(4 * n);
    for (std::size_t p = 0; p < n; ++p) {
        const auto* c = &image.rgba[4 * p];
        const bool has = c[3] != 0;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        d->r[p] = has ? c[0] / 255.0 : nan;
        d->g[p] = has ? c[1] / 255.0 : nan;
        d->b[p] = has ? c[2] / 255.0 : nan;
        // Premultiplied with alpha 0 or 1: GL's bilinear filter then leaves no-data out and
        // renormalises, as core's sampler does.
        for (int k = 0; k < 3; ++k) d->rgba[4 * p + k] = has ? c[k] : 0;
        d->rgba[4 * p + 3] = has ? 255 : 0;
    }
    return d;
}

Camera placeCamera(const CameraSpec& spec, const Scene& s) {
    const glm::dvec3 centre = 0.5 * (s.boxLo + s.boxHi);
    const glm::dvec3 target = spec.target ? s.toLocal(*spec.target) : centre;
    if (spec.eye) {
        if (!spec.target) throw ValueError("render: an explicit eye needs a target (look-at) too");
        if (s.toLocal(*spec.eye) == target)
            throw ValueError("render: the eye and the target are the same point");
        return lookAt(s.toLocal(*spec.eye), target, {0.0, 0.0, 1.0}, spec.fovDeg, spec.width,
                      spec.height);
    }
    if (!(spec.elevationDeg >= -90.0 && spec.elevationDeg <= 90.0))
        throw ValueError("render: elevation must be in -90 .. 90 degrees, got " +
                         std::to_string(spec.elevationDeg));
    const double az = spec.azimuthDeg * std::numbers::pi / 180.0;
    const double el = spec.elevationDeg * std::numbers::pi / 180.0;
    const glm::dvec3 toEye{std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
    // Straight down or up: north is up on screen.
    const bool vertical = std::abs(spec.elevationDeg) > 89.999;
    const glm::dvec3 worldUp = vertical ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
    Camera cam = lookAt(target + toEye, target, worldUp, spec.fovDeg, spec.width, spec.height);
    double dist = spec.distanceM ? *spec.distanceM
                                 : framingDistance(cam, target, s.boxLo, s.boxHi, 0.04);
    if (spec.distanceM) requirePositive(dist, "the camera distance");
    if (!(dist > 0.0)) dist = 1.0;
    cam.eye = target + toEye * dist;
    return cam;
}
} // namespace

Scene makeScene(const StackGrid& grid, const RenderOptions& options) {
    return makeScene(SceneModel{grid.grid(), grid.zBase(), grid.materials(), grid.cellFlags(),
                                grid.maxTop()},
                     options);
}

Scene makeScene(const quadstack::QuadStack& qs, const RenderOptions& options) {
    return makeScene(SceneModel{qs.grid(), qs.zBase(), qs.materials(), qs.cellFlags(), qs.maxTop()},
                     options);
}

Scene makeScene(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                const RenderOptions& options) {
    // The root's highest top is the model's (QuadStack::maxTop, without decoding the pool).
    const float top = bounds.nodeTop.empty() ? 0.0f : bounds.nodeTop[0];
    return makeScene(SceneModel{qs.grid(), qs.zBase(), qs.materials(), qs.cellFlags(), top},
                     options);
}

Scene makeScene(const SceneModel& model, const RenderOptions& options) {
    const auto& g = model.grid;
    if (g.cellCount() == 0) throw ValueError("render: the model has no cells");
    requirePositive(options.zScale, "the vertical exaggeration (--z-scale)");
    if (options.camera.width == 0 || options.camera.height == 0 || options.camera.width > 16384 ||
        options.camera.height > 16384)
        throw ValueError("render: image size " + std::to_string(options.camera.width) + "x" +
                         std::to_string(options.camera.height) +
                         " is outside 1x1 .. 16384x16384");
    if (!(options.camera.fovDeg > 1.0 && options.camera.fovDeg < 170.0))
        throw ValueError("render: field of view must be in 1 .. 170 degrees");
    Scene s;
    s.x0 = g.x0;
    s.y0 = g.y0;
    s.zBase = model.zBase;
    s.zScale = options.zScale;
    s.dx = g.dx;
    s.dy = g.dy;
    s.nx = g.nx;
    s.ny = g.ny;
    s.boxHi = {g.dx * g.nx, g.dy * g.ny, double(model.maxTop) * options.zScale};
    // A model of nothing but unknown still gets a box a ray can enter.
    if (!(s.boxHi.z > 0.0)) s.boxHi.z = std::min(g.dx, g.dy) * 1e-3;
    s.camera = placeCamera(options.camera, s);

    const auto styles = materialStyles(model.materials, options);
    s.shades.resize(styles.size());
    for (std::size_t id = 0; id < styles.size(); ++id) {
        const auto& st = styles[id];
        s.shades[id].rgb = glm::dvec3(st.colour.r, st.colour.g, st.colour.b) / 255.0;
        const double a = st.opacityPerMetre;
        s.shades[id].sigma = a >= 1.0 ? std::numeric_limits<double>::infinity()
                             : a <= 0.0 ? 0.0
                                        : -std::log1p(-a);
        if (a > 0.0 && a < 1.0) s.features.translucent = true;
    }
    for (const auto& p : options.sections) {
        glm::dvec3 n{p.normal.x, p.normal.y, p.normal.z / options.zScale};
        if (!(glm::length(n) > 0.0) || !std::isfinite(glm::length(n)))
            throw ValueError("render: a cutting plane needs a non-zero, finite normal");
        s.planes.push_back({s.toLocal(p.point), glm::normalize(n)});
    }
    s.features.sections = !s.planes.empty();
    if (options.boreholes) {
        const auto flags = model.cellFlags;
        if (std::none_of(flags.begin(), flags.end(),
                         [](std::uint8_t f) { return (f & kCellFlagBorehole) != 0; }))
            throw ValueError("render: borehole display needs borehole cells, and this model has "
                             "none (only models built from boreholes flag them)");
        if (!(options.contextOpacity >= 0.0 && options.contextOpacity <= 1.0))
            throw ValueError("render: the opacity of the cells around boreholes must be in 0 .. 1");
        s.features.boreholes = true;
        s.contextOpacity = options.contextOpacity;
        if (options.contextOpacity > 0.0 && options.contextOpacity < 1.0)
            s.features.translucent = true;
    }
    if (options.drape) s.drape = resolveDrape(*options.drape, options.drapeBlend, s);
    s.features.drape = s.drape != nullptr;
    if (options.cutawayBox) {
        const auto& b = *options.cutawayBox;
        if (!(b.x > 0.0 && b.y > 0.0 && b.z > 0.0) || !std::isfinite(b.x + b.y + b.z))
            throw ValueError("render: the cut-away box needs three positive sizes");
        s.cutawayHalf = 0.5 * glm::dvec3(b.x, b.y, b.z * options.zScale);
        s.features.cutaway = true;
    }
    if (!options.vectors.empty()) {
        s.vectors = std::make_shared<VectorOverlay>(rasteriseVectors(options.vectors, s));
        s.features.vectors = true;
    }
    s.features.stepped = options.mode == SamplingMode::Stepped;
    requirePositive(options.stepRate, "the step rate");
    s.stepLength = std::min(g.dx, g.dy) / (2.0 * options.stepRate);

    const auto& sh = options.shading;
    s.features.shading = sh.enabled;
    if (sh.kernel != 0 && (sh.kernel % 2 == 0 || sh.kernel < 3 || sh.kernel > 15))
        throw ValueError("render: the normal kernel must be odd and in 3 .. 15, got " +
                         std::to_string(sh.kernel));
    if (sh.kernel != 0) {
        s.kernel = sh.kernel;
    } else {
        // As large as a cell appears on screen, within the thesis's 5 .. 9.
        const double dist = glm::length(0.5 * (s.boxLo + s.boxHi) - s.camera.eye);
        const double cellPx = std::min(g.dx, g.dy) / s.camera.pixelFootprint(std::max(dist, 1e-9));
        const double k = 2.0 * std::floor(std::clamp(cellPx, 5.0, 9.0) / 2.0) + 1.0;
        s.kernel = std::uint32_t(std::clamp(k, 5.0, 9.0));
    }
    s.smoothNormals = sh.enabled && sh.smooth;
    s.features.smoothNormals = s.smoothNormals;
    s.ambient = sh.ambient;
    s.diffuse = sh.diffuse;
    s.light = glm::normalize(-s.camera.forward + 0.6 * s.camera.up - 0.4 * s.camera.right);
    s.background = glm::dvec3(options.background.r, options.background.g, options.background.b) /
                   255.0;
    s.transparentBackground = options.transparentBackground;
    return s;
}

} // namespace strata::render
