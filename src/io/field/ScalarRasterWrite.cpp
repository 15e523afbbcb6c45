// Scalar maps as CSV (x, y, value per cell centre) and as NetCDF-4 / CF grids.

#include "strata/io/field/ScalarRasterWrite.hpp"

#include "io/field/CsvOut.hpp"
#include "io/field/FieldNetcdf.hpp"
#include "strata/util/Error.hpp"

#include <limits>

namespace strata::io {

namespace {
void checkRaster(const field::ScalarRaster& r, const std::filesystem::path& path) {
    if (r.values.size() != r.grid.cellCount())
        throw ValueError(path.string() + ": cannot write the scalar raster: it holds " +
                         std::to_string(r.values.size()) + " values for " +
                         std::to_string(r.grid.cellCount()) + " cells");
}
} // namespace

void writeScalarRasterCsv(const field::ScalarRaster& raster, const std::filesystem::path& path) {
    checkRaster(raster, path);
    detail::CsvOut out(path);
    out.header("x,y,value");
    const Grid2D& g = raster.grid;
    for (std::uint32_t j = 0; j < g.ny; ++j)
        for (std::uint32_t i = 0; i < g.nx; ++i) {
            out.number(g.centreX(i));
            out.number(g.centreY(j));
            out.number(raster.at(i, j));
            out.endRecord();
        }
    out.commit();
}

void writeScalarRasterNetcdf(const field::ScalarRaster& raster, const std::filesystem::path& path) {
    checkRaster(raster, path);
    if (raster.grid.cellCount() == 0)
        throw ValueError(path.string() + ": cannot write the scalar raster: it has no cells");
    detail::writeNetcdfAtomically(path, [&](detail::FieldNcWriter& w) {
        w.text(NC_GLOBAL, "title", raster.name.empty() ? "Scalar map" : raster.name);
        auto [dx, dy] = w.horizontalAxes(raster.grid);
        const int crs = w.crs(raster.grid.srs);
        const int v = w.var(detail::ncVariableName(raster.name, "value", {"x", "y", "crs"}),
                            NC_DOUBLE, {dy, dx});
        const double nan = std::numeric_limits<double>::quiet_NaN();
        w.file().check(nc_def_var_fill(w.file().id(), v, 0, &nan), "cannot set _FillValue");
        if (!raster.name.empty())
            w.text(v, "long_name", raster.name);
        if (!raster.unit.empty())
            w.text(v, "units", raster.unit);
        w.gridMapping(v, crs);
        w.endDefine();
        w.put(v, raster.values);
    });
}

} // namespace strata::io
