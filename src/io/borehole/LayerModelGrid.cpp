// The horizontal grid of a layer-model NetCDF file (nlmod / MODFLOW structured grids: x, y
// cell centres, y usually descending) and its grid variables.

#include "io/borehole/LayerModelGrid.hpp"

#include "io/borehole/TextTable.hpp"
#include "io/common/CfAxis.hpp"
#include "io/common/InputLimits.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

namespace strata::io::detail {

namespace {

enum class Role { X, Y, Unknown };

/// A coordinate variable's role along the horizontal grid (a z axis is none).
Role roleOf(const NetcdfFile& file, int var, const std::string& name) {
    auto role = cfAxisRole(file, var, name);
    return role == CfAxisRole::X ? Role::X : role == CfAxisRole::Y ? Role::Y : Role::Unknown;
}

std::optional<int> coordinateVariable(const NetcdfFile& file, int dim) {
    auto v = file.findVar(file.dimName(dim));
    if (v && file.varDims(*v) == std::vector<int>{dim})
        return v;
    return std::nullopt;
}

struct AxisFit {
    CfAxisFit fit;
    std::size_t length = 0;
};

AxisFit fitAxis(const NetcdfFile& file, int dim, Role role, bool compressed) {
    const std::string dimName = file.dimName(dim);
    auto var = coordinateVariable(file, dim);
    if (!var)
        throw ParseError(file.name().string() + ": dimension '" + dimName +
                         "' has no coordinate variable '" + dimName + "(" + dimName +
                         ")' of cell centres");
    AxisFit a;
    a.length = file.dimLength(dim);
    if (a.length == 0 || a.length > UINT32_MAX)
        throw ParseError(file.name().string() + ": coordinate variable '" + dimName +
                         "': " + std::to_string(a.length) + " cells; expected 1 to 2^32 - 1");
    CfAxisRules rules;
    rules.compressed = compressed;
    rules.globalCellSize = role == Role::X ? "delr" : "delc"; // MODFLOW column / row widths
    a.fit = fitCfAxis(file, *var, dimName,
                      readCfCoordinates(file, *var, dimName, a.length, compressed), rules);
    return a;
}

} // namespace

LayerGridAxes readLayerAxes(const NetcdfFile& file, int topVar, const std::string& topName,
                            bool compressed) {
    auto dims = file.varDims(topVar);
    if (dims.size() != 2)
        throw ParseError(file.name().string() + ": variable '" + topName + "' has " +
                         std::to_string(dims.size()) + " dimensions; expected (y, x)");
    Role r0 = Role::Unknown, r1 = Role::Unknown;
    if (auto v = coordinateVariable(file, dims[0]))
        r0 = roleOf(file, *v, file.dimName(dims[0]));
    if (auto v = coordinateVariable(file, dims[1]))
        r1 = roleOf(file, *v, file.dimName(dims[1]));
    // CF order (y, x) unless the coordinates say otherwise.
    const bool swapped = r0 == Role::X || r1 == Role::Y;
    LayerGridAxes axes;
    axes.yDim = swapped ? dims[1] : dims[0];
    axes.xDim = swapped ? dims[0] : dims[1];
    const AxisFit x = fitAxis(file, axes.xDim, Role::X, compressed);
    const AxisFit y = fitAxis(file, axes.yDim, Role::Y, compressed);
    axes.grid.x0 = x.fit.origin;
    axes.grid.y0 = y.fit.origin;
    axes.grid.dx = x.fit.spacing;
    axes.grid.dy = y.fit.spacing;
    axes.grid.nx = std::uint32_t(x.length);
    axes.grid.ny = std::uint32_t(y.length);
    axes.xDescending = x.fit.descending;
    axes.yDescending = y.fit.descending;
    return axes;
}

int layerDimension(const NetcdfFile& file, int var, const LayerGridAxes& axes) {
    auto dims = file.varDims(var);
    std::vector<int> others;
    for (int d : dims)
        if (d != axes.xDim && d != axes.yDim)
            others.push_back(d);
    if (dims.size() != 3 || others.size() != 1)
        throw ParseError(file.name().string() + ": variable '" + file.varName(var) +
                         "' must have three dimensions (layer, " + file.dimName(axes.yDim) + ", " +
                         file.dimName(axes.xDim) + ")");
    return others.front();
}

GridVariable readGridVariable(const NetcdfFile& file, int var, const LayerGridAxes& axes,
                              std::optional<int> layerDim, bool compressed) {
    GridVariable g;
    g.name = file.varName(var);
    const std::string where = file.name().string() + ": variable '" + g.name + "'";
    std::vector<int> want{axes.yDim, axes.xDim};
    if (layerDim)
        want.push_back(*layerDim);
    auto dims = file.varDims(var);
    if (std::set<int>(dims.begin(), dims.end()) != std::set<int>(want.begin(), want.end()) ||
        dims.size() != want.size())
        throw ParseError(where + " must have the dimensions (" +
                         (layerDim ? file.dimName(*layerDim) + ", " : std::string()) +
                         file.dimName(axes.yDim) + ", " + file.dimName(axes.xDim) + ")");
    nc_type type = file.varType(var);
    if (type == NC_CHAR || type == NC_STRING || type > NC_UINT64)
        throw ParseError(where + " is not numeric");
    std::size_t width = 8;
    file.check(nc_inq_type(file.id(), type, nullptr, &width), "cannot read the type of " + where);
    std::uint64_t count = 1;
    std::size_t stride = 1;
    for (std::size_t k = dims.size(); k-- > 0;) {
        const std::size_t len = file.dimLength(dims[k]);
        if (dims[k] == axes.xDim)
            g.strideX = stride;
        else if (dims[k] == axes.yDim)
            g.strideY = stride;
        else
            g.strideLayer = stride;
        count = checkedProduct({count, len}, where.c_str());
        stride *= len;
    }
    checkDecodedSize(file.name(), checkedProduct({count, width}, where.c_str()), compressed,
                     where.c_str());
    g.values.resize(count);
    file.check(nc_get_var_double(file.id(), var, g.values.data()), "cannot read " + g.name);
    for (const char* att : {"_FillValue", "missing_value"})
        if (auto fill = file.numberAttribute(var, att))
            for (double f : *fill)
                if (!std::isnan(f))
                    std::replace(g.values.begin(), g.values.end(), f, std::nan(""));
    return g;
}

namespace {

std::vector<std::string> readStrings(const NetcdfFile& file, int var, std::size_t count) {
    std::vector<char*> raw(count, nullptr);
    file.check(nc_get_var_string(file.id(), var, raw.data()), "cannot read the layer names");
    std::vector<std::string> names;
    for (char* s : raw)
        names.emplace_back(s ? s : "");
    nc_free_string(count, raw.data());
    return names;
}

std::vector<std::string> readChars(const NetcdfFile& file, int var, std::size_t count) {
    auto dims = file.varDims(var);
    const std::size_t width = dims.size() == 2 ? file.dimLength(dims[1]) : 1;
    std::string text(checkedProduct({count, width}, "layer names"), '\0');
    file.check(nc_get_var_text(file.id(), var, text.data()), "cannot read the layer names");
    std::vector<std::string> names;
    for (std::size_t k = 0; k < count; ++k) {
        std::string s = text.substr(k * width, width);
        s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
        names.push_back(trim(s));
    }
    return names;
}

std::vector<std::string> readNumbers(const NetcdfFile& file, int var, std::size_t count) {
    std::vector<double> v(count);
    file.check(nc_get_var_double(file.id(), var, v.data()), "cannot read the layer names");
    std::vector<std::string> names;
    for (double x : v)
        names.push_back(fmt(x));
    return names;
}

} // namespace

std::vector<std::string> readLayerNames(const NetcdfFile& file, std::optional<int> var,
                                        int layerDim) {
    const std::size_t count = file.dimLength(layerDim);
    std::vector<std::string> names;
    if (!var) {
        for (std::size_t k = 0; k < count; ++k)
            names.push_back(std::to_string(k + 1));
        return names;
    }
    const std::string where =
        file.name().string() + ": layer variable '" + file.varName(*var) + "'";
    auto dims = file.varDims(*var);
    const nc_type type = file.varType(*var);
    const bool isChar = type == NC_CHAR && dims.size() == 2 && dims[0] == layerDim;
    if (!isChar && dims != std::vector<int>{layerDim})
        throw ParseError(where + " must be a 1-D variable over dimension '" +
                         file.dimName(layerDim) + "' (or a char array (layer, length))");
    if (type == NC_STRING)
        names = readStrings(file, *var, count);
    else if (isChar)
        names = readChars(file, *var, count);
    else if (type != NC_CHAR && type <= NC_UINT64)
        names = readNumbers(file, *var, count);
    else
        throw ParseError(where + " holds neither strings nor numbers");
    std::set<std::string> seen;
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (names[k].empty())
            throw ParseError(where + ": the name of layer " + std::to_string(k) + " is empty");
        if (!seen.insert(names[k]).second)
            throw ParseError(where + ": layer name '" + names[k] + "' occurs twice");
    }
    return names;
}

} // namespace strata::io::detail
