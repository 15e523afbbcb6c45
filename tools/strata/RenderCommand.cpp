// strata render FILE OUT.png: a preview image of a model, by the OpenGL ray caster (OSMesa)
// or the CPU reference renderer, with the visual operations of thesis 7.2.3-7.2.4.

#include "Command.hpp"
#include "CrashGuard.hpp"
#include "ModelInput.hpp"
#include "NumberChecks.hpp"
#include "RenderArgs.hpp"
#include "RenderReport.hpp"
#include "VectorInput.hpp"

#include "strata/core/StackUpload.hpp"
#include "strata/io/image/MaterialPng.hpp"
#include "strata/io/image/PreviewPng.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/DrapeFile.hpp"
#include "strata/srs/Srs.hpp"
#include "strata/util/Error.hpp"
#include "strata/render/GlRenderer.hpp"
#include "strata/util/Text.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <cmath>
#include <ostream>

namespace strata::cli {

namespace {
// A CLI11 validator that accepts what `parse` accepts and prints its message otherwise.
CLI::Validator parsedBy(std::function<void(const std::string&)> parse, std::string typeName) {
    return CLI::Validator(
        [parse = std::move(parse)](std::string& text) -> std::string {
            try {
                parse(text);
            } catch (const std::invalid_argument& e) {
                return e.what();
            }
            return {};
        },
        std::move(typeName));
}

struct RenderArgs {
    ModelInputArgs model;
    std::string output;
    std::optional<std::string> view, size, eye, target, depth, reportJson, background;
    std::optional<std::string> drape, drapeBands, drapeExtent, cutaway;
    std::vector<std::string> vectors;
    double drapeBlend = 1.0;
    std::optional<double> azimuth, elevation, distance;
    double fov = 30.0, zScale = 1.0, contextOpacity = 0.0, stepRate = 1.0;
    std::vector<std::string> opacity, hide, sections, sectionLines;
    bool boreholes = false, cpu = false, noLegend = false, noShading = false, report = false;
    bool smooth = false;
    std::string mode = "exact";
    unsigned kernel = 0, threads = 0;
};

// A georeferenced drape must be in the model's SRS (Strata does not warp images).
void checkDrapeSrs(const std::string& file, const std::string& drapeSrs, const std::string& modelSrs) {
    if (drapeSrs.empty() || modelSrs.empty() || drapeSrs == modelSrs) return;
    bool same = false;
    try {
        same = srs::Srs::parse(drapeSrs) == srs::Srs::parse(modelSrs);
    } catch (const Error&) {
        same = false;
    }
    if (!same)
        throw ValueError(file + ": the image is in " + drapeSrs + ", the model in " + modelSrs +
                         "; warp the image first, e.g. gdalwarp -t_srs " + modelSrs + " " + file +
                         " draped.tif");
}

render::RenderOptions renderOptions(const RenderArgs& a, const MaterialTable& mats,
                                    const std::string& srs, const TopSurfaceFn& top,
                                    const Streams& s) {
    render::RenderOptions o;
    o.camera = render::viewPreset(a.view ? parseView(*a.view) : render::ViewPreset::Oblique);
    if (a.azimuth) o.camera.azimuthDeg = *a.azimuth;
    if (a.elevation) o.camera.elevationDeg = *a.elevation;
    o.camera.distanceM = a.distance;
    const auto point = [](const std::string& text) {
        const auto v = parseNumberList(text, 3);
        return Point3{v[0], v[1], v[2]};
    };
    if (a.eye) o.camera.eye = point(*a.eye);
    if (a.target) o.camera.target = point(*a.target);
    o.camera.fovDeg = a.fov;
    if (a.size) std::tie(o.camera.width, o.camera.height) = parseImageSize(*a.size);
    o.zScale = a.zScale;
    for (const auto& text : a.opacity) {
        const auto [name, value] = parseMaterialOpacity(text);
        o.opacity[materialByName(mats, name, "--opacity")] = value;
    }
    for (const auto& name : a.hide) o.hidden.push_back(materialByName(mats, name, "--hide"));
    for (const auto& text : a.sections) {
        const auto v = parseNumberList(text, 6);
        o.sections.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
    }
    for (const auto& text : a.sectionLines) {
        const auto v = parseSectionLine(text);
        o.sections.push_back(render::verticalSection(v[0], v[1], v[2], v[3]));
    }
    o.boreholes = a.boreholes;
    o.contextOpacity = a.contextOpacity;
    o.mode = a.mode == "stepped" ? render::SamplingMode::Stepped : render::SamplingMode::Exact;
    o.stepRate = a.stepRate;
    o.shading.enabled = !a.noShading;
    o.shading.kernel = a.kernel;
    o.shading.smooth = a.smooth;
    if (a.cutaway) {
        const auto v = parseNumberList(*a.cutaway, 3);
        o.cutawayBox = Point3{v[0], v[1], v[2]};
    }
    if (a.drape) {
        render::DrapeReadOptions d;
        if (a.drapeBands)
            for (double b : parseNumberList(*a.drapeBands, std::count(a.drapeBands->begin(), a.drapeBands->end(), ',') + 1))
                d.bands.push_back(int(b));
        if (a.drapeExtent) {
            const auto v = parseNumberList(*a.drapeExtent, 4);
            d.extent = std::array<double, 4>{v[0], v[1], v[2], v[3]};
        }
        auto file = [&] {
            ReadCrashGuard guard(*a.drape); // GDAL or OpenImageIO decodes the image
            return render::readDrapeFile(*a.drape, d);
        }();
        checkDrapeSrs(*a.drape, file.srs, srs);
        o.drape = std::move(file.image);
        o.drapeBlend = a.drapeBlend;
    }
    // One colour per layer, chosen to stand out against earth colours.
    static const Rgb kVectorColours[] = {{0, 0, 0}, {220, 0, 120}, {0, 90, 255}, {255, 110, 0}};
    for (std::size_t k = 0; k < a.vectors.size(); ++k)
        o.vectors.push_back(readVectorLayer(a.vectors[k], top, kVectorColours[k % 4], s));
    if (a.background) {
        if (*a.background == "transparent") o.transparentBackground = true;
        else o.background = parseColour(*a.background);
    }
    return o;
}

// Legend: the materials the model uses and the image can show, in id order.
// The corner (of the three the scale bar leaves free) where the legend box covers the fewest
// pixels of the model, so it hides as little as it can.
io::LegendCorner emptiestCorner(const std::vector<io::LegendEntry>& legend,
                                const render::RenderedImage& image) {
    if (legend.empty()) return io::LegendCorner::TopRight;
    const auto [w, h] = io::legendBoxSize(legend);
    const int iw = int(image.width), ih = int(image.height);
    const auto covered = [&](int x0, int y0) {
        std::size_t n = 0;
        for (int y = std::max(0, y0); y < std::min(ih, y0 + h); ++y)
            for (int x = std::max(0, x0); x < std::min(iw, x0 + w); ++x)
                n += std::isfinite(image.depth[std::size_t(y) * image.width + x]);
        return n;
    };
    const std::pair<io::LegendCorner, std::size_t> options[] = {
        {io::LegendCorner::TopRight, covered(iw - w, 0)},
        {io::LegendCorner::TopLeft, covered(0, 0)},
        {io::LegendCorner::BottomRight, covered(iw - w, ih - h)}};
    return std::min_element(std::begin(options), std::end(options),
                            [](const auto& a, const auto& b) { return a.second < b.second; })
        ->first;
}

// Which materials of the table the model's intervals use.
std::vector<bool> usedMaterials(std::size_t count, std::span<const MaterialId> ids) {
    std::vector<bool> used(count, false);
    for (auto id : ids)
        if (id < count) used[id] = true; // a QuadStack's *-intervals are not materials
    return used;
}

io::PreviewAnnotations annotations(const MaterialTable& materials, const std::vector<bool>& used,
                                   const render::Scene& scene, const render::RenderOptions& o,
                                   const render::RenderedImage& image) {
    io::PreviewAnnotations a;
    const auto styles = render::materialStyles(materials, o);
    constexpr std::size_t kMaxEntries = 40;
    std::size_t more = 0;
    for (std::size_t id = 1; id < used.size(); ++id) {
        if (!used[id] || styles[id].opacityPerMetre <= 0.0) continue;
        if (a.legend.size() == kMaxEntries) {
            ++more;
            continue;
        }
        const auto& m = materials.at(MaterialId(id));
        std::string label = m.name.empty() ? m.code : m.name;
        if (!m.code.empty() && m.code != label) label += " (" + m.code + ")";
        a.legend.push_back({label, styles[id].colour});
    }
    if (more) a.legend.push_back({"... " + std::to_string(more) + " more", {255, 255, 255}});
    a.legendCorner = emptiestCorner(a.legend, image);
    // The bar is true at the distance of the model's centre.
    const double dist = glm::length(0.5 * (scene.boxLo + scene.boxHi) - scene.camera.eye);
    const double mpp = scene.camera.pixelFootprint(dist);
    a.scaleBarMetres = io::roundScaleLength(scene.camera.width / 5.0 * mpp);
    a.scaleBarPixels = a.scaleBarMetres / mpp;
    a.caption = "horizontal scale at the model's centre";
    if (o.zScale != 1.0) a.caption += "; heights x " + shortestDecimal(o.zScale);
    return a;
}
} // namespace

Runner declareRender(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    app.footer(
        "Render a preview image (PNG, RGBA 8-bit) of a model by ray casting its stacks: "
        "OpenGL 4.5 off screen through OSMesa (Mesa llvmpipe; no GPU, no display), or the "
        "CPU reference renderer (--cpu). A QuadStack file is ray cast as it is (exact mode; "
        "its stacks in stepped mode). "
        "Materials are named by name or source code. "
        "Opacity is the share of light one metre of real (unexaggerated) path stops: 1 = "
        "opaque, 0 = hidden. Cutting planes remove the side their normal points to. Colours "
        "come from the model's material table, else a fixed palette by material id (ColorBrewer "
        "Paired, then further distinct colours up to 256 materials).");
    declareModelInput(app, a->model);
    app.add_option("OUTPUT", a->output, "the PNG image to write")->required();
    const auto numbers = [](std::size_t n, const char* type) {
        return parsedBy([n](const std::string& t) { parseNumberList(t, n); }, type);
    };
    app.add_option("--view", a->view, "oblique (default), top, north, south, east, west, below")
        ->check(parsedBy([](const std::string& t) { parseView(t); }, "VIEW"));
    app.add_option("--azimuth", a->azimuth, "compass bearing of the camera from the target, "
                                            "degrees (overrides --view's)");
    app.add_option("--elevation", a->elevation, "camera angle above the horizon, degrees, "
                                                "-90 .. 90");
    app.add_option("--distance", a->distance, "camera distance from the target, metres "
                                              "(default: frame the whole model)")
        ->check(positiveNumber());
    app.add_option("--eye", a->eye, "camera position X,Y,Z in map coordinates (with --target)")
        ->check(numbers(3, "X,Y,Z"));
    app.add_option("--target", a->target, "look-at point X,Y,Z in map coordinates")
        ->check(numbers(3, "X,Y,Z"));
    app.add_option("--fov", a->fov, "vertical field of view, degrees (default 30)")
        ->check(CLI::Range(1.0, 170.0));
    app.add_option("--size", a->size, "image size WIDTHxHEIGHT, pixels (default 1056x884)")
        ->check(parsedBy([](const std::string& t) { parseImageSize(t); }, "WxH"));
    app.add_option("--z-scale", a->zScale, "vertical exaggeration (default 1; geology: 5-50)")
        ->check(positiveNumber());
    app.add_option("--opacity", a->opacity, "MATERIAL=OPACITY per metre, 0 .. 1 (repeatable)")
        ->check(parsedBy([](const std::string& t) { parseMaterialOpacity(t); }, "MATERIAL=A"));
    app.add_option("--hide", a->hide, "a material not to draw (repeatable)")->type_name("MATERIAL");
    app.add_option("--section", a->sections,
                   "cutting plane X,Y,Z,NX,NY,NZ: a point and a normal in map coordinates; the "
                   "side the normal points to is cut away (repeatable)")
        ->check(numbers(6, "X,Y,Z,NX,NY,NZ"));
    app.add_option("--section-line", a->sectionLines,
                   "vertical cut through two map points X1,Y1,X2,Y2; what lies left of the "
                   "direction from the first to the second is cut away (repeatable)")
        ->check(parsedBy([](const std::string& t) { parseSectionLine(t); }, "X1,Y1,X2,Y2"));
    auto* drapeOption = app.add_option("--drape", a->drape,
                   "image to drape on the top surface: a georeferenced raster (GeoTIFF, ... "
                   "through GDAL, in the model's SRS) or, with --drape-extent, a PNG/JPEG")
        ->check(CLI::ExistingFile);
    app.add_option("--drape-bands", a->drapeBands, "raster bands for red, green, blue (e.g. "
                                                   "3,2,1 for Landsat), or one band for grey")
        ->check(parsedBy([](const std::string& t) {
            const auto n = std::count(t.begin(), t.end(), ',') + 1;
            if (n != 1 && n != 3) throw std::invalid_argument("give 1 or 3 bands, got '" + t + "'");
            for (double b : parseNumberList(t, std::size_t(n)))
                if (b < 1 || b != std::floor(b))
                    throw std::invalid_argument("bands are numbered from 1, got '" + t + "'");
        }, "B[,G,B]"))
        ->needs(drapeOption);
    app.add_option("--drape-extent", a->drapeExtent, "map extent XMIN,YMIN,XMAX,YMAX of a plain "
                                                     "(not georeferenced) drape image")
        ->check(numbers(4, "XMIN,YMIN,XMAX,YMAX"))
        ->needs(drapeOption);
    app.add_option("--drape-blend", a->drapeBlend, "share of the drape in the top colour, 0 .. 1 "
                                                   "(default 1; the rest is the material's)")
        ->check(CLI::Range(0.0, 1.0))
        ->needs(drapeOption);
    app.add_option("--cutaway", a->cutaway, "cut away a box SX,SY,SZ metres centred on the "
                                            "camera (SZ in real metres), to look inside")
        ->check(numbers(3, "SX,SY,SZ"));
    app.add_option("--vector", a->vectors,
                   "points and polylines to draw with the volume: CSV x,y,z (rows with the same "
                   "id form a polyline) or GeoJSON (2-D positions go on the model's top); "
                   "layers drawn in black, magenta, blue, orange (repeatable)")
        ->check(CLI::ExistingFile);
    auto* boreholesFlag = app.add_flag("--boreholes", a->boreholes,
                 "draw only borehole cells (cell flag) as columns; see --context-opacity");
    app.add_option("--context-opacity", a->contextOpacity,
                   "with --boreholes: opacity factor of the other cells, 0 .. 1 (default 0)")
        ->check(CLI::Range(0.0, 1.0))
        ->needs(boreholesFlag);
    app.add_option("--mode", a->mode, "exact (default: interval boundaries crossed exactly) or "
                                      "stepped (fixed-step marching)")
        ->check(CLI::IsMember({"exact", "stepped"}));
    app.add_option("--step-rate", a->stepRate, "stepped: 2 x RATE samples per cell width (1 = "
                                               "Nyquist, the default)")
        ->check(positiveNumber());
    app.add_option("--kernel", a->kernel, "normal kernel size k (odd, 3 .. 15; default "
                                          "adaptive 5 .. 9)")
        ->check(parsedBy([](const std::string& t) {
            if (t != "3" && t != "5" && t != "7" && t != "9" && t != "11" && t != "13" && t != "15")
                throw std::invalid_argument("must be an odd number in 3 .. 15, got '" + t + "'");
        }, "K"));
    app.add_flag("--no-shading", a->noShading, "flat material colours (no lighting)");
    app.add_flag("--smooth", a->smooth, "smoother normals from every pixel of the k x k window "
                                        "(k^2 depth reads instead of 2 (k - 1))");
    app.add_option("--background", a->background, "RRGGBB or transparent (default ffffff)")
        ->check(parsedBy([](const std::string& t) {
            if (t != "transparent") parseColour(t);
        }, "COLOUR"));
    app.add_option("--depth", a->depth, "also write the depth image (16-bit grey PNG)");
    app.add_flag("--no-legend", a->noLegend, "no legend and no scale bar");
    app.add_flag("--cpu", a->cpu, "render with the CPU reference renderer instead of OpenGL");
    app.add_option("--threads", a->threads, "threads (llvmpipe's LP_NUM_THREADS or the CPU "
                                            "renderer's; 0 = all cores)");
    app.add_flag("--report", a->report, "print error against run time of the sampling modes "
                                        "against the CPU reference");
    app.add_option("--report-json", a->reportJson, "write the --report table as JSON");
    return [a](const Streams& s) {
        // A QuadStack in exact mode is ray cast as it is (thesis 7.3), on OpenGL or the CPU;
        // in stepped mode its stacks are rendered.
        FileFormat format = detectInputFormat(a->model.input, a->model.inputFormat);
        const bool direct = format == FileFormat::QuadStack && a->mode != "stepped";
        std::optional<quadstack::QuadStack> qs;
        StackGrid grid;
        if (direct) {
            ReadCrashGuard guard(a->model.input);
            qs = io::readQuadStackNetcdf(a->model.input);
        } else {
            grid = loadModelInput(a->model, s, format);
        }
        const MaterialTable& materials = direct ? qs->materials() : grid.materials();
        const TopSurfaceFn qsTop = [&qs](double x, double y) -> std::optional<double> {
            const auto c = qs->grid().cellAt(x, y);
            if (!c) return std::nullopt;
            std::vector<MaterialId> m;
            std::vector<float> t;
            qs->stackAt(c->i, c->j, m, t);
            if (t.empty()) return std::nullopt;
            return qs->zBase() + double(t.back());
        };
        const auto options = renderOptions(*a, materials, (direct ? qs->grid() : grid.grid()).srs,
                                           direct ? qsTop : topSurfaceOf(grid), s);
        // The bounds first: the scene takes the model's top from them (one pass over the
        // heightfields). Building them is part of the time reported.
        std::optional<quadstack::RayBounds> bounds;
        const auto tb = std::chrono::steady_clock::now();
        if (direct) bounds = quadstack::computeRayBounds(*qs);
        const auto boundsTime = std::chrono::steady_clock::now() - tb;
        const auto scene = direct ? render::makeScene(*qs, *bounds, options)
                                  : render::makeScene(grid, options);
        std::unique_ptr<render::GlRenderer> gl;
        if (!a->cpu) gl = std::make_unique<render::GlRenderer>(a->threads);
        std::optional<StackUpload> upload; // the CPU renderer's view (GlRenderer makes its own)
        if (!direct && !gl) upload = makeStackUpload(grid);
        const auto t0 = std::chrono::steady_clock::now() - boundsTime; // bounds included
        const auto image =
            direct && gl ? gl->render(*qs, *bounds, scene)
            : direct     ? render::shadeCpu(render::castRaysCpu(*qs, *bounds, scene, a->threads),
                                            scene, a->threads)
            : gl         ? gl->render(grid, scene)
                         : render::renderCpu(grid, *upload, scene, a->threads);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const auto used = usedMaterials(materials.size(),
                                        direct ? qs->entryMaterials() : grid.materialIds());
        io::writePreviewPng(image.rgba, image.width, image.height, a->output,
                            a->noLegend ? io::PreviewAnnotations{}
                                        : annotations(materials, used, scene, options, image));
        if (a->depth) io::writeDepthPng(image.depth, image.width, image.height, *a->depth);
        if (!a->model.quiet) {
            s.err << "strata render: " << a->output << ": " << image.width << "x" << image.height
                  << ", "
                  << (gl ? "OpenGL " + gl->version() : std::string("CPU reference"))
                  << (direct ? ", QuadStack ray cast directly (bounds " +
                                   std::to_string(bounds->bytes()) + " bytes)"
                             : std::string())
                  << ", " << (options.mode == render::SamplingMode::Exact ? "exact" : "stepped")
                  << ", " << shortestDecimal(std::round(ms * 10.0) / 10.0) << " ms\n";
        }
        if (direct && (a->report || a->reportJson)) grid = qs->toStackGrid();
        if (a->report || a->reportJson) renderReport(grid, options, gl.get(), a->threads, s, a->reportJson);
        return 0;
    };
}

} // namespace strata::cli
