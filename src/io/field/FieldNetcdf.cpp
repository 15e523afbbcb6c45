#include "io/field/FieldNetcdf.hpp"

#include "io/common/CfCrs.hpp"
#include "io/common/NetcdfText.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/AtomicFile.hpp"

#include <algorithm>
#include <cmath>

namespace strata::io::detail {

int FieldNcWriter::dim(const char* name, std::size_t length) {
    int d = -1;
    m_file.check(nc_def_dim(m_file.id(), name, length, &d),
                 std::string("cannot define dimension ") + name);
    return d;
}

int FieldNcWriter::var(const std::string& name, nc_type type, std::vector<int> dims) {
    int v = -1;
    m_file.check(nc_def_var(m_file.id(), name.c_str(), type, int(dims.size()), dims.data(), &v),
                 "cannot define variable " + name);
    if (!dims.empty()) {
        m_file.check(nc_def_var_deflate(m_file.id(), v, 1, 1, 4), "cannot set compression");
        m_file.checksum(v); // damage after writing is an error, not data
    }
    return v;
}

int FieldNcWriter::strings(const std::string& name, int dim,
                           const std::vector<std::string>& values) {
    const int v = defineStrings(m_file, name, dim, values);
    m_pending.push_back([this, v, values] { putStrings(m_file, v, values); });
    return v;
}

void FieldNcWriter::text(int var, const char* name, const std::string& value) {
    m_file.check(nc_put_att_text(m_file.id(), var, name, value.size(), value.c_str()),
                 std::string("cannot write attribute ") + name);
}

void FieldNcWriter::number(int var, const char* name, double value) {
    m_file.check(nc_put_att_double(m_file.id(), var, name, NC_DOUBLE, 1, &value),
                 std::string("cannot write attribute ") + name);
}

int FieldNcWriter::crs(const std::string& srs) {
    if (srs.empty())
        return -1;
    int v = var("crs", NC_INT, {});
    text(v, "long_name", "coordinate reference system");
    text(v, stacknc::kAttSrsId, srs);
    if (auto code = stacknc::epsgCode(srs); code >= 0) {
        const long long c = code;
        m_file.check(nc_put_att_longlong(m_file.id(), v, "epsg_code", NC_INT, 1, &c),
                     "cannot write attribute epsg_code");
    }
    putCfGridMapping(m_file, v, srs);
    m_pending.push_back([this, v] {
        int zero = 0;
        m_file.check(nc_put_var_int(m_file.id(), v, &zero), "cannot write variable crs");
    });
    return v;
}

void FieldNcWriter::gridMapping(int var, int crsVar) {
    if (crsVar >= 0)
        text(var, "grid_mapping", "crs");
}

std::pair<int, int> FieldNcWriter::horizontalAxes(const Grid2D& grid) {
    const int dx = dim("x", grid.nx), dy = dim("y", grid.ny);
    const auto axes = cfHorizontalAxes(grid.srs);
    const int vx = var("x", NC_DOUBLE, {dx});
    text(vx, "standard_name", axes.xStandardName);
    text(vx, "long_name", "x of cell centres");
    text(vx, "units", axes.xUnits);
    text(vx, "axis", "X");
    const int vy = var("y", NC_DOUBLE, {dy});
    text(vy, "standard_name", axes.yStandardName);
    text(vy, "long_name", "y of cell centres");
    text(vy, "units", axes.yUnits);
    text(vy, "axis", "Y");
    m_pending.push_back([this, vx, vy, grid] {
        std::vector<double> xs(grid.nx), ys(grid.ny);
        for (std::uint32_t i = 0; i < grid.nx; ++i)
            xs[i] = grid.centreX(i);
        for (std::uint32_t j = 0; j < grid.ny; ++j)
            ys[j] = grid.centreY(j);
        put(vx, xs);
        put(vy, ys);
    });
    return {dx, dy};
}

void FieldNcWriter::endDefine() {
    m_file.check(nc_enddef(m_file.id()), "cannot finish the file header");
    for (auto& f : m_pending)
        f();
    m_pending.clear();
}

void FieldNcWriter::put(int var, const std::vector<double>& values) {
    if (values.empty())
        return;
    m_file.check(nc_put_var_double(m_file.id(), var, values.data()),
                 "cannot write variable " + m_file.varName(var));
}

void FieldNcWriter::put(int var, const std::vector<unsigned short>& values) {
    if (values.empty())
        return;
    m_file.check(nc_put_var_ushort(m_file.id(), var, values.data()),
                 "cannot write variable " + m_file.varName(var));
}

std::string ncVariableName(std::string_view text, const std::string& fallback,
                           const std::vector<std::string>& reserved) {
    std::string out;
    for (char c : text) {
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
        if (ok)
            out += c;
        else if (!out.empty() && out.back() != '_')
            out += '_';
    }
    while (!out.empty() && out.back() == '_')
        out.pop_back();
    if (out.empty())
        out = fallback;
    if (!(out[0] >= 'A' && out[0] <= 'Z') && !(out[0] >= 'a' && out[0] <= 'z'))
        out = "v_" + out;
    if (std::find(reserved.begin(), reserved.end(), out) != reserved.end())
        out += "_value";
    return out;
}

void writeNetcdfAtomically(const std::filesystem::path& path,
                           const std::function<void(FieldNcWriter&)>& write) {
    AtomicFile out(path);
    {
        auto file = NetcdfFile::createNetcdf4(out.tempPath(), path);
        int oldFill = 0;
        file.check(nc_set_fill(file.id(), NC_NOFILL, &oldFill), "cannot disable fill values");
        FieldNcWriter w(file);
        w.text(NC_GLOBAL, "Conventions", "CF-1.8");
        write(w);
        file.close();
    }
    out.commit();
}

std::vector<field::MapPoint> sectionColumnPoints(const field::MaterialRaster& r) {
    std::vector<field::MapPoint> out;
    if (r.plane != field::RasterPlane::Vertical || r.path.empty())
        return out;
    std::vector<double> d(r.path.size(), 0.0);
    for (std::size_t k = 1; k < r.path.size(); ++k)
        d[k] = d[k - 1] + std::hypot(r.path[k].x - r.path[k - 1].x, r.path[k].y - r.path[k - 1].y);
    std::size_t seg = 0;
    for (std::uint32_t c = 0; c < r.grid.nx; ++c) {
        const double s = r.grid.centreX(c);
        while (seg + 2 < r.path.size() && s > d[seg + 1])
            ++seg;
        const auto& a = r.path[seg];
        const auto& b = r.path[std::min(seg + 1, r.path.size() - 1)];
        const double len = d[std::min(seg + 1, r.path.size() - 1)] - d[seg];
        const double t = len > 0.0 ? std::clamp((s - d[seg]) / len, 0.0, 1.0) : 0.0;
        out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
    return out;
}

} // namespace strata::io::detail
