#include "support/GeotopFile.hpp"

#include <netcdf.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace strata::test {

namespace {
void check(int status, const char* what) {
    if (status != NC_NOERR) throw std::runtime_error(std::string(what) + ": " + nc_strerror(status));
}
} // namespace

void writeGeotopFile(const VoxelVolume& v, const std::filesystem::path& path,
                     const GeotopLayout& layout) {
    if (v.type != VoxelType::Int8) throw std::invalid_argument("GeoTOP files hold int8 labels");
    const auto& g = v.geometry.grid;
    const std::uint32_t nz = v.geometry.nz;
    int nc = -1;
    check(nc_create(path.c_str(), NC_CLOBBER | (layout.compress ? NC_NETCDF4 : NC_64BIT_OFFSET), &nc),
          "create");
    int dx, dy, dz;
    check(nc_def_dim(nc, "x", g.nx, &dx), "dim x");
    check(nc_def_dim(nc, "y", g.ny, &dy), "dim y");
    check(nc_def_dim(nc, "z", nz, &dz), "dim z");
    int vx, vy, vz, vl;
    check(nc_def_var(nc, "x", NC_DOUBLE, 1, &dx, &vx), "var x");
    check(nc_def_var(nc, "y", NC_DOUBLE, 1, &dy, &vy), "var y");
    check(nc_def_var(nc, "z", NC_DOUBLE, 1, &dz, &vz), "var z");
    const char* epsg = "7415";
    for (auto [var, name] : {std::pair{vx, "x"}, std::pair{vy, "y"}, std::pair{vz, "z"}}) {
        check(nc_put_att_text(nc, var, "epsg", 4, epsg), "epsg");
        check(nc_put_att_text(nc, var, "units", 1, "m"), "units");
        (void)name;
    }
    int dims[3] = {dx, dy, dz};
    check(nc_def_var(nc, layout.variable, NC_BYTE, 3, dims, &vl), "var lithok");
    signed char fill = -127;
    check(nc_def_var_fill(nc, vl, 0, &fill), "fill");
    if (layout.compress) {
        std::size_t chunk[3] = {std::min<std::size_t>(g.nx, 16), std::min<std::size_t>(g.ny, 16), nz};
        check(nc_def_var_chunking(nc, vl, NC_CHUNKED, chunk), "chunking");
        check(nc_def_var_deflate(nc, vl, 1, 1, 4), "deflate");
    }
    check(nc_enddef(nc), "enddef");
    std::vector<double> xs(g.nx), ys(g.ny), zs(nz);
    for (std::uint32_t i = 0; i < g.nx; ++i) xs[i] = g.centreX(i);
    for (std::uint32_t j = 0; j < g.ny; ++j)
        ys[j] = g.centreY(layout.yDescending ? g.ny - 1 - j : j);
    for (std::uint32_t k = 0; k < nz; ++k) zs[k] = v.geometry.zBase + (k + 0.5) * v.geometry.dz;
    check(nc_put_var_double(nc, vx, xs.data()), "put x");
    check(nc_put_var_double(nc, vy, ys.data()), "put y");
    check(nc_put_var_double(nc, vz, zs.data()), "put z");
    std::vector<signed char> slab(std::size_t(g.ny) * nz);
    for (std::uint32_t i = 0; i < g.nx; ++i) {
        for (std::uint32_t jj = 0; jj < g.ny; ++jj) {
            std::uint32_t j = layout.yDescending ? g.ny - 1 - jj : jj;
            for (std::uint32_t k = 0; k < nz; ++k)
                slab[std::size_t(jj) * nz + k] = static_cast<signed char>(v.label(i, j, k));
        }
        std::size_t start[3] = {i, 0, 0}, count[3] = {1, g.ny, nz};
        check(nc_put_vara_schar(nc, vl, start, count, slab.data()), "put lithok");
    }
    check(nc_close(nc), "close");
}

} // namespace strata::test
