// Axis detection of a voxel NetCDF file: which dimension is x, y or z, and the regular
// geometry its coordinate variable describes.

#include "io/common/InputLimits.hpp"
#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <string>

namespace strata::io::detail {

namespace {

/// The role of a coordinate variable from its axis attribute, standard name or name.
std::optional<Axis> roleOf(const NetcdfFile& file, int var, const std::string& name) {
    if (auto axis = file.textAttribute(var, "axis")) {
        auto a = asciiLower(*axis);
        if (a == "x")
            return Axis::X;
        if (a == "y")
            return Axis::Y;
        if (a == "z")
            return Axis::Z;
        throw ParseError(file.name().string() + ": coordinate variable '" + name + "': axis = \"" +
                         *axis + "\" is not a spatial axis (X, Y or Z)");
    }
    if (auto sn = file.textAttribute(var, "standard_name")) {
        auto s = asciiLower(*sn);
        if (s == "projection_x_coordinate" || s == "longitude" || s == "grid_longitude")
            return Axis::X;
        if (s == "projection_y_coordinate" || s == "latitude" || s == "grid_latitude")
            return Axis::Y;
        if (s == "altitude" || s == "height" || s == "depth" || s.starts_with("height_above"))
            return Axis::Z;
    }
    auto n = asciiLower(name);
    if (n == "x" || n == "lon" || n == "longitude" || n == "easting")
        return Axis::X;
    if (n == "y" || n == "lat" || n == "latitude" || n == "northing")
        return Axis::Y;
    if (n == "z" || n == "height" || n == "altitude" || n == "elevation" || n == "depth")
        return Axis::Z;
    return std::nullopt;
}

/// The coordinate variable of a dimension: the 1-D variable named like it (CF), else any
/// 1-D variable over it that declares an axis.
FileAxis describeDimension(const NetcdfFile& file, const LabelVariable& label, int dim) {
    FileAxis a;
    a.length = file.dimLength(dim);
    const std::string dimName = file.dimName(dim);
    const std::string where = file.name().string() + ": variable '" + label.name + "'";
    if (a.length == 0)
        throw ParseError(where + ": dimension '" + dimName + "' has length 0");
    if (a.length > UINT32_MAX)
        throw ParseError(where + ": dimension '" + dimName + "' has " + std::to_string(a.length) +
                         " cells, more than 2^32 - 1");
    auto isOver = [&](int v) { return file.varDims(v) == std::vector<int>{dim}; };
    if (auto v = file.findVar(dimName); v && isOver(*v)) {
        a.coordVar = *v;
    } else {
        int nvars = 0;
        file.check(nc_inq_nvars(file.id(), &nvars), "cannot list the variables");
        for (int id = 0; id < nvars && a.coordVar < 0; ++id)
            if (isOver(id) && file.textAttribute(id, "axis"))
                a.coordVar = id;
    }
    if (a.coordVar < 0)
        throw ParseError(where + ": dimension '" + dimName +
                         "' has no coordinate variable (a "
                         "1-D variable '" +
                         dimName + "(" + dimName + ")' of cell centres)");
    a.coordName = file.varName(a.coordVar);
    auto role = roleOf(file, a.coordVar, a.coordName);
    if (!role)
        throw ParseError(file.name().string() + ": coordinate variable '" + a.coordName +
                         "': cannot tell whether it is x, y or z; give it an axis attribute "
                         "(X, Y or Z)");
    a.role = *role;
    return a;
}

std::vector<double> readValues(const NetcdfFile& file, int var, const std::string& name,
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
    file.check(nc_get_var_double(file.id(), var, v.data()), "cannot read " + what);
    return v;
}

/// Relative rounding of the storage type of a coordinate variable.
double storageEpsilon(nc_type t) {
    if (t == NC_FLOAT)
        return double(FLT_EPSILON);
    if (t == NC_DOUBLE)
        return DBL_EPSILON;
    return 0.0;
}

struct AxisFit {
    double origin = 0.0;
    double spacing = 1.0;
    bool descending = false;
};

/// The `resolution` attribute of a coordinate variable (number, or text such as "100 m").
std::optional<double> declaredResolution(const NetcdfFile& file, const FileAxis& a) {
    if (auto n = file.numberAttribute(a.coordVar, "resolution"); n && n->size() == 1)
        return std::fabs(n->front());
    if (auto t = file.textAttribute(a.coordVar, "resolution"))
        return std::fabs(std::strtod(t->c_str(), nullptr));
    return std::nullopt;
}

/// Cell size of a one-cell axis from its bounds variable or resolution attribute.
AxisFit fitSingle(const NetcdfFile& file, const FileAxis& a, double value, double sign,
                  CoordinateMode mode, bool compressed) {
    const std::string where = file.name().string() + ": coordinate variable '" + a.coordName + "'";
    if (auto bounds = file.textAttribute(a.coordVar, "bounds")) {
        auto bv = file.findVar(*bounds);
        if (!bv)
            throw ParseError(where + ": bounds = \"" + *bounds + "\" names no variable");
        auto b = readValues(file, *bv, *bounds, 2, compressed);
        double lo = std::min(sign * b[0], sign * b[1]), hi = std::max(sign * b[0], sign * b[1]);
        if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
            throw ParseError(where + ": bounds variable '" + *bounds + "' holds " +
                             shortestDecimal(b[0]) + ", " + shortestDecimal(b[1]) +
                             ", not an interval of positive width");
        return {lo, hi - lo, false};
    }
    auto res = declaredResolution(file, a);
    if (!res)
        throw ParseError(where + " has a single value, so its cell size is unknown; add a "
                                 "'resolution' attribute or a 'bounds' variable to it");
    if (!(*res > 0.0) || !std::isfinite(*res))
        throw ParseError(where + ": resolution " + shortestDecimal(*res) +
                         " is not a positive cell size");
    return {mode == CoordinateMode::Centre ? value - *res / 2 : value, *res, false};
}

/// Check that coordinates are finite, strictly monotonic and regular; fit origin and step.
AxisFit fitAxis(const NetcdfFile& file, const FileAxis& a, std::vector<double> v,
                CoordinateMode mode, bool compressed) {
    const std::string where = file.name().string() + ": coordinate variable '" + a.coordName + "'";
    // CF: a vertical axis with positive = "down" holds depths; heights are their negation.
    double sign = 1.0;
    if (auto p = file.textAttribute(a.coordVar, "positive"); p && asciiLower(*p) == "down")
        sign = -1.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i]))
            throw ParseError(where + ": value at index " + std::to_string(i) + " is " +
                             shortestDecimal(v[i]) + "; coordinates must be finite");
        v[i] *= sign;
    }
    if (v.size() == 1)
        return fitSingle(file, a, v[0], sign, mode, compressed);
    const std::size_t n = v.size();
    const double step = (v[n - 1] - v[0]) / double(n - 1);
    const bool descending = step < 0;
    for (std::size_t i = 1; i < n; ++i)
        if (descending ? !(v[i] < v[i - 1]) : !(v[i] > v[i - 1]))
            throw ParseError(where + " is not strictly monotonic at index " + std::to_string(i) +
                             " (" + shortestDecimal(sign * v[i - 1]) + " then " +
                             shortestDecimal(sign * v[i]) +
                             "); coordinates must strictly increase or decrease");
    double maxAbs = std::max(std::fabs(v[0]), std::fabs(v[n - 1]));
    // The storage type's rounding of large coordinates must not count as irregular spacing.
    const double tol =
        std::max(1e-6 * std::fabs(step), 4.0 * storageEpsilon(file.varType(a.coordVar)) * maxAbs);
    for (std::size_t i = 1; i < n; ++i)
        if (std::fabs((v[i] - v[i - 1]) - step) > tol)
            throw ParseError(where + " has irregular spacing at index " + std::to_string(i) +
                             ": step " + shortestDecimal(v[i] - v[i - 1]) +
                             " but the mean step is " + shortestDecimal(step) + " (tolerance " +
                             shortestDecimal(tol) + "); a voxel model needs a regular grid");
    // A declared resolution that agrees with the coordinates is exact where the mean step
    // carries the rounding of large coordinates (1e7 m origins with 0.1 m cells).
    double spacing = std::fabs(step);
    if (auto res = declaredResolution(file, a); res && std::fabs(*res - spacing) <= tol)
        spacing = *res;
    const double low = std::min(v[0], v[n - 1]);
    return {mode == CoordinateMode::Centre ? low - spacing / 2 : low, spacing, descending};
}

/// Refuse label arrays the file cannot hold before anything is allocated.
void checkLabelBytes(const NetcdfFile& file, const ClassicHeader& header,
                     const LabelVariable& label, const std::vector<int>& dims, bool compressed) {
    const std::string what = "variable '" + label.name + "'";
    const std::string where = file.name().string() + ": " + what;
    try {
        std::uint64_t labels = 1;
        for (int d : dims)
            labels = checkedProduct({labels, file.dimLength(d)}, where.c_str());
        auto bytes = checkedProduct({labels, voxelTypeSize(label.type)}, where.c_str());
        checkDecodedSize(file.name(), bytes, compressed, what.c_str());
    } catch (const ValueError& e) {
        throw ParseError(e.what());
    }
    if (header.status != ClassicHeader::Status::Valid)
        return;
    // netCDF zero-fills reads past the end of a classic file: check its extent ourselves.
    std::error_code ec;
    auto size = std::filesystem::file_size(file.name(), ec);
    if (!ec && header.dataEnd > size)
        throw ParseError(file.name().string() + ": the file is truncated: its header declares " +
                         std::to_string(header.dataEnd) + " bytes of data but the file has only " +
                         std::to_string(size));
}

} // namespace

std::array<FileAxis, 3> readAxes(const NetcdfFile& file, const ClassicHeader& header,
                                 const LabelVariable& variable, CoordinateMode mode,
                                 VoxelGeometry& geometry) {
    const int format = file.format();
    const bool compressed = format == NC_FORMAT_NETCDF4 || format == NC_FORMAT_NETCDF4_CLASSIC;
    auto dimIds = file.varDims(variable.id);
    checkLabelBytes(file, header, variable, dimIds, compressed);
    std::array<FileAxis, 3> dims;
    for (std::size_t p = 0; p < 3; ++p) {
        dims[p] = describeDimension(file, variable, dimIds[p]);
        for (std::size_t q = 0; q < p; ++q)
            if (dims[q].role == dims[p].role)
                throw ParseError(file.name().string() + ": variable '" + variable.name +
                                 "': coordinate variables '" + dims[q].coordName + "' and '" +
                                 dims[p].coordName + "' are both the " + axisName(dims[p].role) +
                                 " axis");
    }
    for (auto& a : dims) {
        auto values = readValues(file, a.coordVar, a.coordName, a.length, compressed);
        auto fit = fitAxis(file, a, std::move(values), mode, compressed);
        a.descending = fit.descending;
        const auto n = std::uint32_t(a.length);
        switch (a.role) {
        case Axis::X:
            geometry.grid.x0 = fit.origin, geometry.grid.dx = fit.spacing, geometry.grid.nx = n;
            break;
        case Axis::Y:
            geometry.grid.y0 = fit.origin, geometry.grid.dy = fit.spacing, geometry.grid.ny = n;
            break;
        case Axis::Z:
            geometry.zBase = fit.origin, geometry.dz = fit.spacing, geometry.nz = n;
            break;
        }
    }
    return dims;
}

} // namespace strata::io::detail
