// Layer models (REGIS II / nlmod style NetCDF) straight into stacks: every cell's units,
// top down, become intervals; zero-thickness units vanish; inactive or NaN spans are unknown.

#include "strata/io/borehole/LayerModel.hpp"

#include "io/borehole/LayerModelGrid.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/io/borehole/UnitLegend.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace strata::io {

namespace {

using detail::GridVariable;
using detail::LayerGridAxes;

/// Surfaces closer than this are one surface (metres): a bottom this far above its top is
/// float noise of the writer, not crossing surfaces.
constexpr double kSurfaceTolM = 1e-3;

/// Marks an interval of unknown material in the per-cell layer lists.
constexpr int kUnknownLayer = -1;

/// The id of the variable given in the options (must exist) or the first default present.
std::optional<int> findVariable(const NetcdfFile& file, const std::string& given,
                                std::initializer_list<const char*> defaults, const char* option) {
    if (!given.empty()) {
        if (auto v = file.findVar(given))
            return v;
        throw ParseError(file.name().string() + ": no variable '" + given + "' (option " + option +
                         ")");
    }
    for (const char* d : defaults)
        if (auto v = file.findVar(d))
            return v;
    return std::nullopt;
}

/// Everything read from the file, in memory.
struct LayerModelData {
    LayerGridAxes axes;
    GridVariable top;
    GridVariable surfaces; // bottoms, or thicknesses if `isThickness`
    bool isThickness = false;
    std::optional<GridVariable> idomain;
    std::vector<GridVariable> properties;
    std::vector<std::string> propertyUnits;
    std::vector<std::string> layers; // codes, top down
    std::string srs;
};

std::string srsOf(const NetcdfFile& file, int topVar, const std::string& option) {
    if (!option.empty())
        return option;
    auto gm = file.textAttribute(topVar, "grid_mapping");
    auto var = gm ? file.findVar(*gm) : std::nullopt;
    if (!var)
        return {};
    if (auto code = file.textAttribute(*var, "epsg_code"))
        return *code;
    if (auto n = file.numberAttribute(*var, "epsg"); n && n->size() == 1)
        return "EPSG:" + std::to_string(std::llround(n->front()));
    return {};
}

LayerModelData readData(const NetcdfFile& file, const LayerModelReadOptions& o) {
    const int format = file.format();
    const bool compressed = format == NC_FORMAT_NETCDF4 || format == NC_FORMAT_NETCDF4_CLASSIC;
    const std::string name = file.name().string();
    auto topVar = findVariable(file, o.topVariable, {"top"}, "topVariable");
    if (!topVar)
        throw ParseError(name + ": no top surface variable 'top'; name it with topVariable");
    LayerModelData d;
    d.axes = detail::readLayerAxes(file, *topVar, file.varName(*topVar), compressed);
    auto surfaces =
        findVariable(file, o.bottomVariable, {"bot", "botm", "bottom"}, "bottomVariable");
    if (!surfaces && o.bottomVariable.empty()) {
        surfaces =
            findVariable(file, o.thicknessVariable, {"thickness", "thick"}, "thicknessVariable");
        d.isThickness = surfaces.has_value();
    }
    if (!surfaces)
        throw ParseError(name + ": no unit bottoms ('bot', 'botm', 'bottom') and no "
                                "thicknesses ('thickness'); name one with bottomVariable or "
                                "thicknessVariable");
    const int layerDim = detail::layerDimension(file, *surfaces, d.axes);
    d.top = detail::readGridVariable(file, *topVar, d.axes, std::nullopt, compressed);
    d.surfaces = detail::readGridVariable(file, *surfaces, d.axes, layerDim, compressed);
    if (auto v = findVariable(file, o.idomainVariable, {"idomain"}, "idomainVariable"))
        d.idomain = detail::readGridVariable(file, *v, d.axes, layerDim, compressed);
    for (const auto& p : o.properties) {
        if (p.empty())
            throw ValueError(name + ": an empty name in the properties option");
        auto v = findVariable(file, p, {}, "properties");
        d.properties.push_back(detail::readGridVariable(file, *v, d.axes, layerDim, compressed));
        d.propertyUnits.push_back(file.textAttribute(*v, "units").value_or(""));
    }
    d.layers = detail::readLayerNames(
        file, findVariable(file, o.layerVariable, {"layer"}, "layerVariable"), layerDim);
    d.srs = srsOf(file, *topVar, o.srs);
    d.axes.grid.srs = d.srs;
    return d;
}

/// One span of a cell, top down: unit `layer` (or unknown) from `bottomM` up to the bottom of
/// the span above (or the top surface).
struct Span {
    double bottomM;
    int layer;
};

/// The spans of one cell, top down; throws ValueError for crossing surfaces.
std::vector<Span> cellSpans(const LayerModelData& d, const LayerModelReadOptions& o,
                            std::uint32_t i, std::uint32_t j, const std::string& file) {
    const std::size_t fx = d.axes.fileX(i), fy = d.axes.fileY(j);
    double cur = d.top.at(0, fx, fy);
    std::vector<Span> spans;
    if (!std::isfinite(cur))
        return spans;
    bool pendingUnknown = false;
    for (std::size_t k = 0; k < d.layers.size(); ++k) {
        const double s = d.surfaces.at(k, fx, fy);
        if (std::isnan(s)) {
            if (o.nan == LayerNanMeaning::Absent)
                continue;
            if (d.isThickness)
                break; // nothing below is anchored any more: unknown down to z_base
            pendingUnknown = true;
            continue;
        }
        double bottom = d.isThickness ? cur - s : s;
        if (bottom > cur + kSurfaceTolM || std::isinf(bottom))
            throw ValueError(file + ": unit '" + d.layers[k] + "' in cell (" + std::to_string(i) +
                             ", " + std::to_string(j) +
                             ") at x = " + detail::fmt(d.axes.grid.centreX(i)) +
                             ", y = " + detail::fmt(d.axes.grid.centreY(j)) + ": " +
                             (d.isThickness ? "thickness " + detail::fmt(s) + " m is negative"
                                            : "bottom " + detail::fmt(s) + " m is above its top " +
                                                  detail::fmt(cur) + " m") +
                             "; surfaces must not cross");
        bottom = std::min(bottom, cur);
        if (bottom == cur && !pendingUnknown)
            continue;
        bool active = true;
        if (d.idomain) {
            const double a = d.idomain->at(k, fx, fy);
            active = std::isfinite(a) && a > 0;
        }
        spans.push_back({bottom, pendingUnknown || !active ? kUnknownLayer : int(k)});
        pendingUnknown = false;
        cur = bottom;
    }
    return spans;
}

/// Per-cell intervals bottom up, as layer indices (kUnknownLayer for unknown) and float tops.
struct CellIntervals {
    std::vector<std::uint64_t> offsets{0};
    std::vector<int> layer;
    std::vector<float> top;
};

/// Append one cell bottom up: relative float tops, spans that round to nothing dropped,
/// adjacent unknowns merged, trailing unknowns dropped (canonical form, DESIGN.md).
void appendCell(CellIntervals& out, double topM, const std::vector<Span>& spans, double zBaseM) {
    const std::size_t begin = out.layer.size();
    float previous = 0.0f;
    auto push = [&](int layer, double upperM) {
        const float rel = float(upperM - zBaseM);
        if (!(rel > previous))
            return;
        if (out.layer.size() > begin && out.layer.back() == layer)
            out.top.back() = rel;
        else
            out.layer.push_back(layer), out.top.push_back(rel);
        previous = rel;
    };
    if (!spans.empty())
        push(kUnknownLayer, spans.back().bottomM);
    for (std::size_t k = spans.size(); k-- > 0;)
        push(spans[k].layer, k == 0 ? topM : spans[k - 1].bottomM);
    while (out.layer.size() > begin && out.layer.back() == kUnknownLayer)
        out.layer.pop_back(), out.top.pop_back();
    out.offsets.push_back(out.layer.size());
}

} // namespace

StackGrid readLayerModel(const std::filesystem::path& path, const LayerModelReadOptions& options) {
    const auto file = NetcdfFile::openRead(path);
    const LayerModelData d = readData(file, options);
    const Grid2D& grid = d.axes.grid;
    std::vector<std::vector<Span>> spans(grid.cellCount());
    double zBase = std::numeric_limits<double>::infinity();
    for (std::uint32_t j = 0; j < grid.ny; ++j)
        for (std::uint32_t i = 0; i < grid.nx; ++i) {
            auto& s = spans[grid.cellNumber({i, j})];
            s = cellSpans(d, options, i, j, path.string());
            if (!s.empty())
                zBase = std::min(zBase, s.back().bottomM);
        }
    if (!std::isfinite(zBase))
        zBase = 0.0; // no unit anywhere: every stack is empty

    CellIntervals cells;
    std::vector<bool> used(d.layers.size(), false);
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        auto ij = grid.cellIndex(c);
        appendCell(cells, d.top.at(0, d.axes.fileX(ij.i), d.axes.fileY(ij.j)), spans[c], zBase);
        for (auto k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
            if (cells.layer[k] != kUnknownLayer)
                used[std::size_t(cells.layer[k])] = true;
    }
    spans.clear();

    const auto legends = [&] {
        std::vector<UnitLegend> l;
        for (const auto& p : options.legendCsvs)
            l.push_back(readUnitLegendCsv(p));
        return l;
    }();
    MaterialTable materials;
    std::vector<MaterialId> idOf(d.layers.size(), kUnknownMaterial);
    for (std::size_t k = 0; k < d.layers.size(); ++k) {
        if (!used[k])
            continue;
        Material m{d.layers[k], d.layers[k], std::nullopt};
        if (const Material* known = findUnit(legends, d.layers[k]))
            m.name = known->name, m.colour = known->colour;
        idOf[k] = materials.add(std::move(m));
    }

    StackBuildSpec spec;
    spec.grid = grid;
    spec.zBase = zBase;
    spec.materials = std::move(materials);
    for (std::size_t p = 0; p < d.properties.size(); ++p)
        spec.properties.push_back({d.properties[p].name, d.propertyUnits[p]});
    // The cells are canonical already (one material per layer, unknowns merged), so the
    // builder's merging leaves them as they are; it assembles them with their properties.
    return buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        thread_local std::vector<float> values;
        values.resize(d.properties.size());
        const auto ij = grid.cellIndex(c);
        for (auto k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k) {
            const int layer = cells.layer[k];
            for (std::size_t p = 0; p < values.size(); ++p)
                values[p] = layer == kUnknownLayer
                                ? std::nanf("")
                                : float(d.properties[p].at(std::size_t(layer), d.axes.fileX(ij.i),
                                                           d.axes.fileY(ij.j)));
            sink.push(layer == kUnknownLayer ? kUnknownMaterial : idOf[std::size_t(layer)],
                      cells.top[k], values);
        }
    });
}

bool isLayerModelNetcdf(const std::filesystem::path& path) {
    try {
        auto file = NetcdfFile::openRead(path);
        auto top = file.findVar("top");
        if (!top || file.varDims(*top).size() != 2) return false;
        for (const char* name : {"bot", "botm", "bottom", "thickness"})
            if (auto v = file.findVar(name); v && file.varDims(*v).size() == 3) return true;
    } catch (const std::exception&) {
    }
    return false;
}

} // namespace strata::io
