#include "io/voxel/VoxelTestFiles.hpp"

#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace strata::test {

namespace {

void must(int status, const std::string& what) {
    if (status != NC_NOERR)
        throw std::runtime_error(what + ": " + nc_strerror(status));
}

int axisOf(char c) { return c == 'x' ? 0 : c == 'y' ? 1 : 2; }

void storeLabel(std::uint8_t* p, VoxelType t, std::int64_t v) {
    switch (voxelTypeSize(t)) {
    case 1:
        *p = std::uint8_t(v);
        break;
    case 2: {
        auto x = std::uint16_t(v);
        std::memcpy(p, &x, 2);
        break;
    }
    default: {
        auto x = std::uint32_t(v);
        std::memcpy(p, &x, 4);
        break;
    }
    }
}

nc_type typeOf(VoxelType t) {
    switch (t) {
    case VoxelType::Int8:
        return NC_BYTE;
    case VoxelType::UInt8:
        return NC_UBYTE;
    case VoxelType::Int16:
        return NC_SHORT;
    case VoxelType::UInt16:
        return NC_USHORT;
    case VoxelType::Int32:
        return NC_INT;
    }
    return NC_NAT;
}

} // namespace

NcBuilder::NcBuilder(const std::filesystem::path& path, int mode) {
    must(nc_create(path.c_str(), NC_CLOBBER | mode, &m_id), "nc_create " + path.string());
}

NcBuilder::~NcBuilder() {
    if (m_id >= 0)
        nc_close(m_id);
}

int NcBuilder::dim(const std::string& name, std::size_t length) {
    int d = -1;
    must(nc_def_dim(m_id, name.c_str(), length, &d), "nc_def_dim " + name);
    return d;
}

int NcBuilder::var(const std::string& name, nc_type type, const std::vector<int>& dims) {
    int v = -1;
    must(nc_def_var(m_id, name.c_str(), type, int(dims.size()), dims.data(), &v),
         "nc_def_var " + name);
    return v;
}

int NcBuilder::coord(const std::string& name, const std::vector<double>& values) {
    int d = dim(name, values.size());
    int v = var(name, NC_DOUBLE, {d});
    m_pending.emplace_back(v, values);
    return v;
}

void NcBuilder::text(int var, const std::string& name, const std::string& value) {
    must(nc_put_att_text(m_id, var, name.c_str(), value.size(), value.c_str()), "att " + name);
}

void NcBuilder::numbers(int var, const std::string& name, nc_type type,
                        const std::vector<double>& values) {
    must(nc_put_att_double(m_id, var, name.c_str(), type, values.size(), values.data()),
         "att " + name);
}

void NcBuilder::endDef() {
    must(nc_enddef(m_id), "nc_enddef");
    m_defining = false;
    for (const auto& [v, values] : m_pending)
        must(nc_put_var_double(m_id, v, values.data()), "put");
    m_pending.clear();
}

void NcBuilder::put(int var, const void* data) {
    if (m_defining)
        endDef();
    must(nc_put_var(m_id, var, data), "nc_put_var");
}

int NcBuilder::close() {
    if (m_defining)
        endDef();
    int status = nc_close(m_id);
    m_id = -1;
    return status;
}

namespace {

/// The label variable with its _FillValue, flag and grid mapping attributes.
int defineLabels(NcBuilder& f, const VoxelVolume& v, const NcLayout& layout,
                 const std::vector<int>& dims) {
    const nc_type t = typeOf(v.type);
    int lv = f.var(layout.variable, t, dims);
    if (layout.fillValue && v.nodata)
        f.numbers(lv, "_FillValue", t, {double(*v.nodata)});
    if (layout.flags && !v.legend.empty()) {
        std::vector<double> codes;
        std::string meanings;
        for (const auto& [code, m] : v.legend) {
            codes.push_back(double(code));
            std::string w = m.name;
            for (auto& ch : w)
                ch = ch == ' ' ? '_' : ch;
            meanings += (meanings.empty() ? "" : " ") + w;
        }
        f.numbers(lv, "flag_values", t, codes);
        f.text(lv, "flag_meanings", meanings);
    }
    if (layout.crsWkt) {
        int crs = f.var("crs", NC_INT, {});
        f.text(crs, "crs_wkt", *layout.crsWkt);
        f.text(lv, "grid_mapping", "crs");
    }
    return lv;
}

/// The labels in the file's order, with its flips.
std::vector<std::uint8_t> fileOrderLabels(const VoxelVolume& v, const NcLayout& layout) {
    const auto& g = v.geometry;
    const std::array<std::size_t, 3> n = {g.grid.nx, g.grid.ny, g.nz};
    const std::size_t size = voxelTypeSize(v.type);
    std::vector<std::uint8_t> data(g.voxelCount() * size);
    const std::array<int, 3> role = {axisOf(layout.dims[0]), axisOf(layout.dims[1]),
                                     axisOf(layout.dims[2])};
    std::array<std::size_t, 3> a{}, ijk{};
    std::size_t pos = 0;
    for (a[0] = 0; a[0] < n[std::size_t(role[0])]; ++a[0])
        for (a[1] = 0; a[1] < n[std::size_t(role[1])]; ++a[1])
            for (a[2] = 0; a[2] < n[std::size_t(role[2])]; ++a[2], ++pos) {
                for (std::size_t p = 0; p < 3; ++p) {
                    auto r = std::size_t(role[p]);
                    ijk[r] = layout.descending[r] ? n[r] - 1 - a[p] : a[p];
                }
                storeLabel(
                    data.data() + pos * size, v.type,
                    v.label(std::uint32_t(ijk[0]), std::uint32_t(ijk[1]), std::uint32_t(ijk[2])));
            }
    return data;
}

} // namespace

void writeTestNetcdf(const std::filesystem::path& path, const VoxelVolume& v,
                     const NcLayout& layout) {
    const auto& g = v.geometry;
    const std::array<std::size_t, 3> n = {g.grid.nx, g.grid.ny, g.nz};
    const std::array<double, 3> origin = {g.grid.x0, g.grid.y0, g.zBase};
    const std::array<double, 3> step = {g.grid.dx, g.grid.dy, g.dz};
    const char* names[3] = {"x", "y", "z"};
    const char* axes[3] = {"X", "Y", "Z"};
    NcBuilder f(path, layout.mode);
    std::array<int, 3> dimOf{}, coordOf{};
    for (char c : layout.dims)
        dimOf[std::size_t(axisOf(c))] = f.dim(names[axisOf(c)], n[std::size_t(axisOf(c))]);
    for (std::size_t a = 0; a < 3; ++a) {
        auto& cv = coordOf[a];
        cv = f.var(names[a], layout.coordType, {dimOf[a]});
        f.text(cv, "axis", axes[a]);
        f.text(cv, "units", "m");
        for (const auto& [key, value] : layout.coordText)
            f.text(cv, key, value);
        if (layout.coordEpsgNumber)
            f.numbers(cv, "epsg", NC_INT, {double(*layout.coordEpsgNumber)});
        if (layout.resolution)
            f.numbers(cv, "resolution", NC_DOUBLE, {step[a]});
    }
    std::vector<int> dims;
    for (char c : layout.dims)
        dims.push_back(dimOf[std::size_t(axisOf(c))]);
    int lv = defineLabels(f, v, layout, dims);
    f.endDef();
    for (std::size_t a = 0; a < 3; ++a) {
        std::vector<double> c(n[a]);
        for (std::size_t i = 0; i < c.size(); ++i) {
            std::size_t cell = layout.descending[a] ? c.size() - 1 - i : i;
            c[i] = origin[a] + (double(cell) + (layout.corner ? 0.0 : 0.5)) * step[a];
        }
        must(nc_put_var_double(f.id(), coordOf[a], c.data()), "coordinates");
    }
    f.put(lv, fileOrderLabels(v, layout).data());
    must(f.close(), "nc_close");
}

void expectSameVoxels(const VoxelVolume& e, const VoxelVolume& a, double relTol) {
    const auto& ge = e.geometry;
    const auto& ga = a.geometry;
    ASSERT_EQ(ge.grid.nx, ga.grid.nx);
    ASSERT_EQ(ge.grid.ny, ga.grid.ny);
    ASSERT_EQ(ge.nz, ga.nz);
    ASSERT_EQ(e.type, a.type);
    auto near = [&](double x, double y, const char* what) {
        EXPECT_NEAR(x, y, relTol * std::max({std::fabs(x), std::fabs(y), 1.0})) << what;
    };
    near(ge.grid.x0, ga.grid.x0, "x0");
    near(ge.grid.y0, ga.grid.y0, "y0");
    near(ge.zBase, ga.zBase, "zBase");
    near(ge.grid.dx, ga.grid.dx, "dx");
    near(ge.grid.dy, ga.grid.dy, "dy");
    near(ge.dz, ga.dz, "dz");
    EXPECT_EQ(e.nodata, a.nodata);
    std::uint64_t mismatches = 0;
    for (std::uint32_t k = 0; k < ge.nz; ++k)
        for (std::uint32_t j = 0; j < ge.grid.ny; ++j)
            for (std::uint32_t i = 0; i < ge.grid.nx; ++i)
                if (e.label(i, j, k) != a.label(i, j, k) && ++mismatches <= 5)
                    ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << "): expected "
                                  << e.label(i, j, k) << ", read " << a.label(i, j, k);
    EXPECT_EQ(mismatches, 0u);
}

void writeGeotopLegendCsv(const std::filesystem::path& path) {
    std::ofstream out(path);
    out << "code,name,r,g,b\n";
    for (const auto& [code, m] : geotopLithoklasseLegend())
        out << code << ",\"" << m.name << "\"," << int(m.colour->r) << "," << int(m.colour->g)
            << "," << int(m.colour->b) << "\n";
}

} // namespace strata::test
