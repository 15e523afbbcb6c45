// Point fields as CSV and as a CF discrete sampling geometry of featureType point.

#include "strata/io/field/PointFieldWrite.hpp"

#include "io/common/CfCrs.hpp"
#include "io/field/CsvOut.hpp"
#include "io/field/FieldNetcdf.hpp"
#include "strata/util/Error.hpp"

#include <limits>

namespace strata::io {

namespace {
void checkField(const field::PointField& f, const std::filesystem::path& path) {
    const std::string where = path.string() + ": cannot write the point field: ";
    if (f.components != 1 && f.components != 3)
        throw ValueError(where + "it has " + std::to_string(f.components) +
                         " values per point; only scalars (1) and vectors (3) can be written");
    if (f.values.size() != f.points.size() * f.components)
        throw ValueError(where + "it holds " + std::to_string(f.values.size()) + " values for " +
                         std::to_string(f.points.size()) + " points of " +
                         std::to_string(f.components) + " component(s)");
}
} // namespace

void writePointFieldCsv(const field::PointField& f, const std::filesystem::path& path) {
    checkField(f, path);
    detail::CsvOut out(path);
    out.header(f.components == 1 ? "x,y,z,value" : "x,y,z,nx,ny,nz");
    for (std::size_t p = 0; p < f.points.size(); ++p) {
        out.number(f.points[p].x);
        out.number(f.points[p].y);
        out.number(f.points[p].z);
        for (std::uint32_t c = 0; c < f.components; ++c)
            out.number(f.values[p * f.components + c]);
        out.endRecord();
    }
    out.commit();
}

void writePointFieldNetcdf(const field::PointField& f, const std::filesystem::path& path) {
    checkField(f, path);
    if (f.points.empty())
        throw ValueError(path.string() + ": cannot write the point field: it has no points");
    detail::writeNetcdfAtomically(path, [&](detail::FieldNcWriter& w) {
        w.text(NC_GLOBAL, "featureType", "point");
        w.text(NC_GLOBAL, "title", f.name.empty() ? "Point field" : f.name);
        const int obs = w.dim("obs", f.points.size());
        const auto axes = cfHorizontalAxes(f.srs);
        const int crs = w.crs(f.srs);
        const int vx = w.var("x", NC_DOUBLE, {obs});
        w.text(vx, "standard_name", axes.xStandardName);
        w.text(vx, "units", axes.xUnits);
        w.text(vx, "axis", "X");
        const int vy = w.var("y", NC_DOUBLE, {obs});
        w.text(vy, "standard_name", axes.yStandardName);
        w.text(vy, "units", axes.yUnits);
        w.text(vy, "axis", "Y");
        const int vz = w.var("z", NC_DOUBLE, {obs});
        w.text(vz, "long_name", "height above the vertical datum");
        w.text(vz, "units", "m");
        w.text(vz, "positive", "up");
        w.text(vz, "axis", "Z");
        const std::string base = detail::ncVariableName(f.name, "value", {"x", "y", "z", "crs"});
        std::vector<int> vars;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::uint32_t c = 0; c < f.components; ++c) {
            const std::string suffix = f.components == 1 ? "" : std::string("_") + "xyz"[c];
            const int v = w.var(base + suffix, NC_DOUBLE, {obs});
            w.file().check(nc_def_var_fill(w.file().id(), v, 0, &nan), "cannot set _FillValue");
            const std::string label = f.name.empty() ? "value" : f.name;
            w.text(v, "long_name",
                   f.components == 1 ? label : label + ", " + "xyz"[c] + " component");
            if (!f.unit.empty())
                w.text(v, "units", f.unit);
            w.text(v, "coordinates", "x y z");
            w.gridMapping(v, crs);
            vars.push_back(v);
        }
        w.endDefine();
        std::vector<double> xs, ys, zs;
        for (const auto& p : f.points) {
            xs.push_back(p.x);
            ys.push_back(p.y);
            zs.push_back(p.z);
        }
        w.put(vx, xs);
        w.put(vy, ys);
        w.put(vz, zs);
        for (std::uint32_t c = 0; c < f.components; ++c) {
            std::vector<double> v(f.points.size());
            for (std::size_t p = 0; p < v.size(); ++p)
                v[p] = f.values[p * f.components + c];
            w.put(vars[c], v);
        }
    });
}

} // namespace strata::io
