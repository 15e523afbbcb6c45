// Slices and sections as CSV (one record per cell) and as NetCDF-4 / CF categorical grids.

#include "strata/io/field/MaterialRasterWrite.hpp"

#include "io/field/CsvOut.hpp"
#include "io/field/FieldNetcdf.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/Error.hpp"

namespace strata::io {

namespace {

void checkRaster(const field::MaterialRaster& r, const std::filesystem::path& path) {
    const std::string where = path.string() + ": cannot write the material raster: ";
    if (r.values.size() != r.grid.cellCount())
        throw ValueError(where + "it holds " + std::to_string(r.values.size()) + " values for " +
                         std::to_string(r.grid.cellCount()) + " cells");
    for (MaterialId id : r.values)
        if (!r.materials.contains(id))
            throw ValueError(where + "material id " + std::to_string(id) +
                             " is not in its material table");
}

/// Variables of the material table and the categorical grid.
struct MaterialVars {
    int id = -1, name = -1, code = -1, material = -1;
};

MaterialVars defineMaterials(detail::FieldNcWriter& w, const field::MaterialRaster& r,
                             std::vector<int> dims) {
    const auto& entries = r.materials.entries();
    MaterialVars v;
    const int table = w.dim(stacknc::kDimMaterial, entries.size());
    v.id = w.var(stacknc::kVarMaterialId, NC_USHORT, {table});
    w.text(v.id, "long_name", "material id, the value of material");
    std::vector<std::string> names, codes;
    for (const auto& m : entries) {
        names.push_back(m.name);
        codes.push_back(m.code);
    }
    v.name = w.strings(stacknc::kVarMaterialName, table, names);
    w.text(v.name, "long_name", "material name");
    v.code = w.strings(stacknc::kVarMaterialCode, table, codes);
    w.text(v.code, "long_name", "material code in the source data");
    v.material = w.var(stacknc::kVarMaterial, NC_USHORT, std::move(dims));
    w.text(v.material, "long_name",
           r.plane == field::RasterPlane::Vertical ? "material in the section"
                                                   : "material in the slice");
    std::vector<unsigned short> ids(entries.size());
    std::string meanings;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        ids[k] = static_cast<unsigned short>(k);
        meanings += (k ? " " : "") + stacknc::cfFlagWord(entries[k].name, k);
    }
    w.file().check(nc_put_att_ushort(w.file().id(), v.material, "flag_values", NC_USHORT,
                                     ids.size(), ids.data()),
                   "cannot write attribute flag_values");
    w.text(v.material, "flag_meanings", meanings);
    return v;
}

void writeMaterials(detail::FieldNcWriter& w, const field::MaterialRaster& r,
                    const MaterialVars& v) {
    const auto& entries = r.materials.entries();
    std::vector<unsigned short> ids(entries.size());
    for (std::size_t k = 0; k < entries.size(); ++k)
        ids[k] = static_cast<unsigned short>(k);
    w.put(v.id, ids);
    w.put(v.material, std::vector<unsigned short>(r.values.begin(), r.values.end()));
}

void writeSlice(detail::FieldNcWriter& w, const field::MaterialRaster& r) {
    w.text(NC_GLOBAL, "title", "Horizontal slice of a layered geological model");
    auto [dx, dy] = w.horizontalAxes(r.grid);
    const int crs = w.crs(r.grid.srs);
    const int h = w.var("height", NC_DOUBLE, {});
    w.text(h, "long_name", "height of the slice above the vertical datum");
    w.text(h, "units", "m");
    w.text(h, "positive", "up");
    const auto v = defineMaterials(w, r, {dy, dx});
    w.gridMapping(v.material, crs);
    w.endDefine();
    w.put(h, std::vector<double>{r.height});
    writeMaterials(w, r, v);
}

void writeSection(detail::FieldNcWriter& w, const field::MaterialRaster& r) {
    w.text(NC_GLOBAL, "title", "Vertical section of a layered geological model");
    const Grid2D& g = r.grid;
    const int dd = w.dim("distance", g.nx), dz = w.dim("z", g.ny);
    const int dv = w.dim("vertex", r.path.size());
    const int vd = w.var("distance", NC_DOUBLE, {dd});
    w.text(vd, "long_name", "distance along the section path of the column centre");
    w.text(vd, "units", "m");
    const int vz = w.var("z", NC_DOUBLE, {dz});
    w.text(vz, "long_name", "height of the row centre above the vertical datum");
    w.text(vz, "units", "m");
    w.text(vz, "positive", "up");
    w.text(vz, "axis", "Z");
    const int crs = w.crs(g.srs);
    std::vector<int> mapVars;
    for (const char* name : {"column_x", "column_y", "path_x", "path_y"}) {
        const bool column = name[0] == 'c';
        const bool isX = name[std::string_view(name).size() - 1] == 'x';
        const int var = w.var(name, NC_DOUBLE, {column ? dd : dv});
        w.text(var, "standard_name", isX ? "projection_x_coordinate" : "projection_y_coordinate");
        w.text(var, "long_name",
               std::string(isX ? "x" : "y") +
                   (column ? " of the column's point on the path" : " of the path vertex"));
        if (!g.srs.empty())
            w.text(var, "srs_id", g.srs);
        mapVars.push_back(var);
    }
    const auto v = defineMaterials(w, r, {dz, dd});
    w.text(v.material, "coordinates", "column_x column_y");
    w.gridMapping(v.material, crs);
    w.endDefine();
    std::vector<double> ds(g.nx), zs(g.ny), cx, cy, px, py;
    for (std::uint32_t i = 0; i < g.nx; ++i)
        ds[i] = g.centreX(i);
    for (std::uint32_t j = 0; j < g.ny; ++j)
        zs[j] = g.centreY(j);
    for (const auto& p : detail::sectionColumnPoints(r)) {
        cx.push_back(p.x);
        cy.push_back(p.y);
    }
    for (const auto& p : r.path) {
        px.push_back(p.x);
        py.push_back(p.y);
    }
    w.put(vd, ds);
    w.put(vz, zs);
    w.put(mapVars[0], cx);
    w.put(mapVars[1], cy);
    w.put(mapVars[2], px);
    w.put(mapVars[3], py);
    writeMaterials(w, r, v);
}

} // namespace

void writeMaterialRasterCsv(const field::MaterialRaster& raster,
                            const std::filesystem::path& path) {
    checkRaster(raster, path);
    const bool section = raster.plane == field::RasterPlane::Vertical;
    const auto columns = detail::sectionColumnPoints(raster);
    if (section && columns.size() != raster.grid.nx)
        throw ValueError(path.string() + ": cannot write the section: it has no path");
    detail::CsvOut out(path);
    out.header(section ? "distance,x,y,z,material_code,material_name"
                       : "x,y,z,material_code,material_name");
    const Grid2D& g = raster.grid;
    for (std::uint32_t j = 0; j < g.ny; ++j)
        for (std::uint32_t i = 0; i < g.nx; ++i) {
            const auto& m = raster.materials.at(raster.at(i, j));
            if (section) {
                out.number(g.centreX(i));
                out.number(columns[i].x);
                out.number(columns[i].y);
                out.number(g.centreY(j));
            } else {
                out.number(g.centreX(i));
                out.number(g.centreY(j));
                out.number(raster.height);
            }
            out.text(m.code);
            out.text(m.name);
            out.endRecord();
        }
    out.commit();
}

void writeMaterialRasterNetcdf(const field::MaterialRaster& raster,
                               const std::filesystem::path& path) {
    checkRaster(raster, path);
    if (raster.grid.cellCount() == 0)
        throw ValueError(path.string() + ": cannot write the material raster: it has no cells");
    if (raster.plane == field::RasterPlane::Vertical && raster.path.size() < 2)
        throw ValueError(path.string() + ": cannot write the section: it has no path");
    detail::writeNetcdfAtomically(path, [&](detail::FieldNcWriter& w) {
        if (raster.plane == field::RasterPlane::Vertical)
            writeSection(w, raster);
        else
            writeSlice(w, raster);
    });
}

} // namespace strata::io
