// Writing a dense voxel volume as a CF NetCDF-4 file (dims z, y, x; z slowest).

#include "io/common/CfCrs.hpp"
#include "io/common/NetcdfText.hpp"
#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace strata::io {

namespace {

using detail::Axis;

/// Largest z-band written per call (and kept as the transposition buffer).
constexpr std::size_t kMaxBandBytes = std::size_t(64) << 20;

struct Ids {
    int dims[3] = {-1, -1, -1}; // z, y, x
    int coords[3] = {-1, -1, -1};
    int labels = -1;
    int names = -1;                 // material_name(material_table, material_name_strlen)
    std::vector<std::string> nameValues; // its values, in flag_values order
};

void putText(const NetcdfFile& f, int var, const char* name, const std::string& value) {
    f.check(nc_put_att_text(f.id(), var, name, value.size(), value.c_str()),
            std::string("cannot write attribute ") + name);
}

/// A CF flag_meanings word: letters, digits and _ - . + @ only (spaces become '_').
std::string flagMeaning(const Material& m, std::int64_t code) {
    std::string s = m.name.empty() ? std::to_string(code) : m.name;
    for (auto& c : s) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '-' || c == '.' || c == '+' || c == '@';
        if (!ok)
            c = '_';
    }
    return s;
}

std::string hexColour(const std::optional<Rgb>& c) {
    if (!c)
        return "none";
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c->r, c->g, c->b);
    return buf;
}

void defineCoordinate(const NetcdfFile& f, Ids& ids, Axis axis, double resolution,
                      const CfHorizontalAxes& horizontal) {
    static const char* names[3] = {"x", "y", "z"};
    const std::string standard[3] = {horizontal.xStandardName, horizontal.yStandardName,
                                     "altitude"};
    const std::string units[3] = {horizontal.xUnits, horizontal.yUnits, "m"};
    static const char* longNames[3] = {"x of cell centre", "y of cell centre",
                                       "height of voxel centre"};
    const int a = int(axis), slot = 2 - a;
    int& var = ids.coords[slot];
    f.check(nc_def_var(f.id(), names[a], NC_DOUBLE, 1, &ids.dims[slot], &var),
            std::string("cannot define coordinate variable ") + names[a]);
    f.checksum(var);
    putText(f, var, "standard_name", standard[a]);
    putText(f, var, "long_name", longNames[a]);
    putText(f, var, "units", units[a]);
    putText(f, var, "axis", axis == Axis::X ? "X" : axis == Axis::Y ? "Y" : "Z");
    if (axis == Axis::Z)
        putText(f, var, "positive", "up");
    // The cell size, so that an axis of one cell still has a geometry.
    f.check(nc_put_att_double(f.id(), var, "resolution", NC_DOUBLE, 1, &resolution),
            "cannot write attribute resolution");
}

void defineLegend(const NetcdfFile& f, Ids& ids, const VoxelVolume& v) {
    const int var = ids.labels;
    auto [lo, hi] = voxelTypeRange(v.type);
    std::vector<long long> codes;
    std::string meanings, colours;
    std::vector<std::string> names;
    bool anyColour = false;
    for (const auto& [code, material] : v.legend) {
        if (code < lo || code > hi)
            continue; // not a label this type can hold
        codes.push_back(code);
        meanings += (meanings.empty() ? "" : " ") + flagMeaning(material, code);
        colours += (colours.empty() ? "" : " ") + hexColour(material.colour);
        names.push_back(material.name);
        anyColour = anyColour || material.colour.has_value();
    }
    if (codes.empty())
        return;
    const nc_type t = detail::netcdfType(v.type);
    f.check(nc_put_att_longlong(f.id(), var, "flag_values", t, codes.size(), codes.data()),
            "cannot write attribute flag_values");
    putText(f, var, "flag_meanings", meanings);
    // flag_meanings cannot hold spaces or punctuation: keep the exact names beside it, as a
    // char array (see NetcdfText.hpp for why not an NC_STRING attribute), material_name[k]
    // naming flag_values[k].
    int table = -1;
    f.check(nc_def_dim(f.id(), detail::kVoxelNameTableDim, names.size(), &table),
            "cannot define dimension material_table");
    ids.names = defineStrings(f, detail::kVoxelNameVar, table, names);
    putText(f, ids.names, "long_name", "exact material name of each of " + std::string(
                                           "the label variable's flag_values"));
    ids.nameValues = std::move(names);
    if (anyColour)
        putText(f, var, "flag_colors", colours);
}

std::size_t bandSlabs(const VoxelVolume& v, std::size_t chunk[3]) {
    const auto& g = v.geometry;
    const std::size_t size = voxelTypeSize(v.type);
    chunk[2] = std::min<std::size_t>(g.grid.nx, 128);
    chunk[1] = std::min<std::size_t>(g.grid.ny, 128);
    std::size_t cz =
        std::max<std::size_t>(1, (std::size_t(1) << 20) / (chunk[1] * chunk[2] * size));
    const std::size_t slabBytes = std::size_t(g.grid.cellCount()) * size;
    cz = std::min(cz, std::max<std::size_t>(1, kMaxBandBytes / slabBytes));
    chunk[0] = std::min<std::size_t>(cz, g.nz);
    return chunk[0];
}

void defineLabels(const NetcdfFile& f, Ids& ids, const VoxelVolume& v,
                  const VoxelNetcdfWriteOptions& o, std::size_t chunk[3], bool hasCrs) {
    const nc_type t = detail::netcdfType(v.type);
    f.check(nc_def_var(f.id(), o.variable.c_str(), t, 3, ids.dims, &ids.labels),
            "cannot define variable '" + o.variable + "'");
    f.check(nc_def_var_chunking(f.id(), ids.labels, NC_CHUNKED, chunk), "cannot set chunking");
    f.checksum(ids.labels); // damage after writing is an error, not labels
    if (o.deflateLevel > 0)
        f.check(nc_def_var_deflate(f.id(), ids.labels, 1, 1, o.deflateLevel),
                "cannot set compression");
    if (v.nodata) {
        long long fill = *v.nodata;
        f.check(nc_put_att_longlong(f.id(), ids.labels, "_FillValue", t, 1, &fill),
                "cannot write attribute _FillValue");
    } else {
        f.check(nc_def_var_fill(f.id(), ids.labels, NC_NOFILL, nullptr), "cannot set fill mode");
    }
    putText(f, ids.labels, "long_name", "material label");
    if (hasCrs)
        putText(f, ids.labels, "grid_mapping", "crs");
    defineLegend(f, ids, v);
}

void defineCrs(const NetcdfFile& f, const std::string& srs) {
    int var = -1;
    f.check(nc_def_var(f.id(), "crs", NC_INT, 0, nullptr, &var), "cannot define variable crs");
    putText(f, var, "srs_id", srs);
    auto colon = srs.find(':');
    if (colon != std::string::npos && srs.substr(0, colon) == "EPSG" &&
        detail::parseInteger(srs.substr(colon + 1)))
        putText(f, var, "epsg_code", srs);
    putCfGridMapping(f, var, srs);
}

void writeCoordinates(const NetcdfFile& f, const Ids& ids, const VoxelGeometry& g) {
    auto centres = [](double origin, double step, std::size_t n) {
        std::vector<double> c(n);
        for (std::size_t i = 0; i < n; ++i)
            c[i] = origin + (double(i) + 0.5) * step;
        return c;
    };
    auto x = centres(g.grid.x0, g.grid.dx, g.grid.nx);
    auto y = centres(g.grid.y0, g.grid.dy, g.grid.ny);
    auto z = centres(g.zBase, g.dz, g.nz);
    f.check(nc_put_var_double(f.id(), ids.coords[2], x.data()), "cannot write x");
    f.check(nc_put_var_double(f.id(), ids.coords[1], y.data()), "cannot write y");
    f.check(nc_put_var_double(f.id(), ids.coords[0], z.data()), "cannot write z");
}

/// Slabs [k0, k0 + count) of a z-fastest volume, x fastest, into `out`.
template <std::size_t N>
void transposeBand(const VoxelVolume& v, std::size_t k0, std::size_t count, std::uint8_t* out) {
    const std::size_t cells = v.geometry.grid.cellCount(), nz = v.geometry.nz;
    for (std::size_t c = 0; c < cells; ++c) {
        const std::uint8_t* column = v.data.data() + (c * nz + k0) * N;
        for (std::size_t q = 0; q < count; ++q)
            std::memcpy(out + (q * cells + c) * N, column + q * N, N);
    }
}

void writeLabels(const NetcdfFile& f, const Ids& ids, const VoxelVolume& v, std::size_t band,
                 const ProgressFn& progress) {
    const auto& g = v.geometry;
    const std::size_t size = voxelTypeSize(v.type), nz = g.nz;
    const std::size_t slabBytes = std::size_t(g.grid.cellCount()) * size;
    const bool zFastest = v.order == VoxelOrder::ZFastest;
    std::vector<std::uint8_t> buffer(zFastest ? band * slabBytes : 0);
    for (std::size_t k0 = 0; k0 < nz; k0 += band) {
        const std::size_t count = std::min(band, nz - k0);
        const std::uint8_t* src = v.data.data() + k0 * slabBytes;
        if (zFastest) {
            if (size == 1)
                transposeBand<1>(v, k0, count, buffer.data());
            else if (size == 2)
                transposeBand<2>(v, k0, count, buffer.data());
            else
                transposeBand<4>(v, k0, count, buffer.data());
            src = buffer.data();
        }
        const std::size_t start[3] = {k0, 0, 0};
        const std::size_t shape[3] = {count, g.grid.ny, g.grid.nx};
        f.check(nc_put_vara(f.id(), ids.labels, start, shape, src),
                "cannot write labels at z index " + std::to_string(k0));
        reportProgress(progress, "writing", double(k0 + count) / double(nz));
    }
}

void checkWritable(const VoxelVolume& v, const std::filesystem::path& path,
                   const VoxelNetcdfWriteOptions& o) {
    const std::string where = path.string() + ": ";
    try {
        v.geometry.validate();
    } catch (const ValueError& e) {
        throw ValueError(where + e.what());
    }
    if (v.data.size() != v.geometry.voxelCount() * voxelTypeSize(v.type))
        throw ValueError(where + "the volume holds " + std::to_string(v.data.size()) +
                         " bytes of labels, not " + std::to_string(v.geometry.voxelCount()) +
                         " labels of " + std::string(voxelTypeName(v.type)));
    auto [lo, hi] = voxelTypeRange(v.type);
    if (v.nodata && (*v.nodata < lo || *v.nodata > hi))
        throw ValueError(where + "nodata " + std::to_string(*v.nodata) + " does not fit " +
                         std::string(voxelTypeName(v.type)));
    if (o.deflateLevel < 0 || o.deflateLevel > 9)
        throw ValueError(where + "deflate level " + std::to_string(o.deflateLevel) +
                         " is not in 0-9");
    if (o.variable.empty() || o.variable == "x" || o.variable == "y" || o.variable == "z" ||
        o.variable == "crs")
        throw ValueError(where + "'" + o.variable + "' cannot name the label variable");
}

} // namespace

void writeVoxelNetcdf(const VoxelVolume& volume, const std::filesystem::path& path,
                      const VoxelNetcdfWriteOptions& options) {
    checkWritable(volume, path, options);
    const auto& g = volume.geometry;
    AtomicFile out(path);
    {
        auto f = NetcdfFile::createNetcdf4(out.tempPath(), path);
        Ids ids;
        f.check(nc_def_dim(f.id(), "z", g.nz, &ids.dims[0]), "cannot define dimension z");
        f.check(nc_def_dim(f.id(), "y", g.grid.ny, &ids.dims[1]), "cannot define dimension y");
        f.check(nc_def_dim(f.id(), "x", g.grid.nx, &ids.dims[2]), "cannot define dimension x");
        const auto horizontal = cfHorizontalAxes(g.grid.srs);
        defineCoordinate(f, ids, Axis::Z, g.dz, horizontal);
        defineCoordinate(f, ids, Axis::Y, g.grid.dy, horizontal);
        defineCoordinate(f, ids, Axis::X, g.grid.dx, horizontal);
        std::size_t chunk[3];
        const std::size_t band = bandSlabs(volume, chunk);
        const bool hasCrs = !g.grid.srs.empty();
        defineLabels(f, ids, volume, options, chunk, hasCrs);
        if (hasCrs)
            defineCrs(f, g.grid.srs);
        putText(f, NC_GLOBAL, "Conventions", "CF-1.8");
        putText(f, NC_GLOBAL, "source", "Strata voxel model");
        f.check(nc_enddef(f.id()), "cannot finish the header");
        writeCoordinates(f, ids, g);
        if (ids.names >= 0) putStrings(f, ids.names, ids.nameValues);
        writeLabels(f, ids, volume, band, options.progress);
        f.close();
    }
    out.commit();
}

} // namespace strata::io
