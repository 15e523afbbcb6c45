#include "io/common/CfAxis.hpp"

#include "io/common/InputLimits.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>

namespace strata::io::detail {

std::optional<CfAxisRole> cfAxisRole(const NetcdfFile& file, int var, const std::string& name) {
    if (auto axis = file.textAttribute(var, "axis")) {
        auto a = asciiLower(*axis);
        if (a == "x")
            return CfAxisRole::X;
        if (a == "y")
            return CfAxisRole::Y;
        if (a == "z")
            return CfAxisRole::Z;
        throw ParseError(file.name().string() + ": coordinate variable '" + name + "': axis = \"" +
                         *axis + "\" is not a spatial axis (X, Y or Z)");
    }
    if (auto sn = file.textAttribute(var, "standard_name")) {
        auto s = asciiLower(*sn);
        if (s == "projection_x_coordinate" || s == "longitude" || s == "grid_longitude")
            return CfAxisRole::X;
        if (s == "projection_y_coordinate" || s == "latitude" || s == "grid_latitude")
            return CfAxisRole::Y;
        if (s == "altitude" || s == "height" || s == "depth" || s.starts_with("height_above"))
            return CfAxisRole::Z;
    }
    auto n = asciiLower(name);
    if (n == "x" || n == "lon" || n == "longitude" || n == "easting")
        return CfAxisRole::X;
    if (n == "y" || n == "lat" || n == "latitude" || n == "northing")
        return CfAxisRole::Y;
    if (n == "z" || n == "height" || n == "altitude" || n == "elevation" || n == "depth")
        return CfAxisRole::Z;
    return std::nullopt;
}

std::vector<double> readCfCoordinates(const NetcdfFile& file, int var, const std::string& name,
                                      std::size_t count, bool compressed) {
    nc_type t = file.varType(var);
    if (t == NC_CHAR || t == NC_STRING || t > NC_STRING)
        throw ParseError(file.name().string() + ": coordinate variable '" + name +
                         "' is not numeric");
    std::string what = "coordinate variable '" + name + "'";
    std::size_t width = 8;
    file.check(nc_inq_type(file.id(), t, nullptr, &width), "cannot read the type of " + what);
    try {
        // The stored width, not the decoded one: float coordinates take 4 bytes in the file.
        checkDecodedSize(file.name(), std::uint64_t(count) * width, compressed, what.c_str());
    } catch (const ValueError& e) {
        throw ParseError(e.what());
    }
    std::vector<double> v(count);
    file.checkRead(nc_get_var_double(file.id(), var, v.data()), var);
    return v;
}

namespace {

/// Relative rounding of the storage type of a coordinate variable.
double storageEpsilon(nc_type t) {
    if (t == NC_FLOAT)
        return double(FLT_EPSILON);
    if (t == NC_DOUBLE)
        return DBL_EPSILON;
    return 0.0;
}

/// The `resolution` attribute of a coordinate variable (number, or text such as "100 m").
std::optional<double> declaredResolution(const NetcdfFile& file, int var) {
    if (auto n = file.numberAttribute(var, "resolution"); n && n->size() == 1)
        return std::fabs(n->front());
    if (auto t = file.textAttribute(var, "resolution"))
        return std::fabs(std::strtod(t->c_str(), nullptr));
    return std::nullopt;
}

/// A one-cell axis: bounds, else resolution, else the global cell size attribute.
CfAxisFit fitSingle(const NetcdfFile& file, int var, const std::string& where, double value,
                    double sign, const CfAxisRules& rules) {
    if (auto bounds = file.textAttribute(var, "bounds")) {
        auto bv = file.findVar(*bounds);
        if (!bv)
            throw ParseError(where + ": bounds = \"" + *bounds + "\" names no variable");
        auto b = readCfCoordinates(file, *bv, *bounds, 2, rules.compressed);
        double lo = std::min(sign * b[0], sign * b[1]), hi = std::max(sign * b[0], sign * b[1]);
        if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
            throw ParseError(where + ": bounds variable '" + *bounds + "' holds " +
                             shortestDecimal(b[0]) + ", " + shortestDecimal(b[1]) +
                             ", not an interval of positive width");
        return {lo, hi - lo, false};
    }
    auto size = declaredResolution(file, var);
    if (!size && rules.globalCellSize)
        if (auto g = file.numberAttribute(NC_GLOBAL, rules.globalCellSize); g && !g->empty())
            size = std::fabs(g->front());
    if (!size)
        throw ParseError(where +
                         " has a single value, so its cell size is unknown; add a "
                         "'resolution' attribute or a 'bounds' variable to it" +
                         (rules.globalCellSize
                              ? std::string(" (or the global ") + rules.globalCellSize + ")"
                              : std::string()));
    if (!(*size > 0.0) || !std::isfinite(*size))
        throw ParseError(where + ": resolution " + shortestDecimal(*size) +
                         " is not a positive cell size");
    return {rules.centres ? value - *size / 2 : value, *size, false};
}

} // namespace

CfAxisFit fitCfAxis(const NetcdfFile& file, int var, const std::string& name, std::vector<double> v,
                    const CfAxisRules& rules) {
    const std::string where = file.name().string() + ": coordinate variable '" + name + "'";
    // CF: a vertical axis with positive = "down" holds depths; heights are their negation.
    double sign = 1.0;
    if (auto p = file.textAttribute(var, "positive"); p && asciiLower(*p) == "down")
        sign = -1.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i]))
            throw ParseError(where + ": value at index " + std::to_string(i) + " is " +
                             shortestDecimal(v[i]) + "; coordinates must be finite");
        v[i] *= sign;
    }
    if (v.empty())
        throw ParseError(where + " has no values");
    if (v.size() == 1)
        return fitSingle(file, var, where, v[0], sign, rules);
    const std::size_t n = v.size();
    const double step = (v[n - 1] - v[0]) / double(n - 1);
    const bool descending = step < 0;
    for (std::size_t i = 1; i < n; ++i)
        if (descending ? !(v[i] < v[i - 1]) : !(v[i] > v[i - 1]))
            throw ParseError(where + " is not strictly monotonic at index " + std::to_string(i) +
                             " (" + shortestDecimal(sign * v[i - 1]) + " then " +
                             shortestDecimal(sign * v[i]) +
                             "); coordinates must strictly increase or decrease");
    const double maxAbs = std::max(std::fabs(v[0]), std::fabs(v[n - 1]));
    // A millionth of a cell, or the storage type's rounding of large coordinates (1e7 m
    // origins in float, printed decimals in double), whichever is larger: none of them is a
    // real irregularity. Each value is
    // compared with the straight line through the ends, so rounding never accumulates.
    const double tol = std::max(
        {1e-6 * std::fabs(step), 4.0 * storageEpsilon(file.varType(var)) * maxAbs, 1e-12 * maxAbs});
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double expected = v[0] + double(i) * step;
        if (std::fabs(v[i] - expected) > tol)
            throw ParseError(where + " has irregular spacing at index " + std::to_string(i) +
                             ": value " + shortestDecimal(sign * v[i]) +
                             " but a regular axis has " + shortestDecimal(sign * expected) +
                             " (tolerance " + shortestDecimal(tol) +
                             "); only regular grids are read");
    }
    // A declared resolution that agrees with the coordinates is exact where the mean step
    // carries the rounding of large coordinates (1e7 m origins with 0.1 m cells).
    double spacing = std::fabs(step);
    if (auto res = declaredResolution(file, var); res && std::fabs(*res - spacing) <= tol)
        spacing = *res;
    const double low = std::min(v[0], v[n - 1]);
    return {rules.centres ? low - spacing / 2 : low, spacing, descending};
}

} // namespace strata::io::detail
