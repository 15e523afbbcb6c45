#include "io/netcdf/StackNetcdfHeader.hpp"

#include "io/common/CfCrs.hpp"
#include "io/common/NetcdfText.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <cmath>
#include <limits>

namespace strata::io::stacknc {

void HeaderWriter::defineGlobals(const FileFormat& format) {
    const int g = NC_GLOBAL;
    m_root.putText(g, "Conventions", "CF-1.8");
    m_root.putText(g, "title", format.title);
    m_root.putText(g, "comment", format.comment);
    m_root.putText(g, kAttFormat, format.name);
    m_root.putInt(g, kAttFormatVersion, format.version);
    const Grid2D& grid = m_header.grid;
    m_root.putDouble(g, "x0", grid.x0);
    m_root.putDouble(g, "y0", grid.y0);
    m_root.putDouble(g, "dx", grid.dx);
    m_root.putDouble(g, "dy", grid.dy);
    if (const auto& source = m_header.voxelSource) {
        m_root.putDouble(g, kAttVoxelDz, source->dz);
        m_root.putInt(g, kAttVoxelNz, source->nz, NC_UINT);
        m_root.putText(g, kAttVoxelType, std::string(voxelTypeName(source->type)));
        if (source->nodata) m_root.putInt(g, kAttVoxelNodata, *source->nodata, NC_INT64);
    }
}

void HeaderWriter::defineGridDims() {
    m_root.defineDim(kDimX, m_header.grid.nx);
    m_root.defineDim(kDimY, m_header.grid.ny);
    m_dimCell = m_root.defineDim(kDimCell, m_header.grid.cellCount());
}

void HeaderWriter::defineGridVars() {
    const Grid2D& grid = m_header.grid;
    const auto dimX = m_root.file().findDim(kDimX), dimY = m_root.file().findDim(kDimY);
    const auto axes = cfHorizontalAxes(grid.srs);
    m_varX = m_root.defineVar(kVarX, NC_DOUBLE, {*dimX});
    m_root.putText(m_varX, "standard_name", axes.xStandardName);
    m_root.putText(m_varX, "long_name", "x of cell centres");
    m_root.putText(m_varX, "units", axes.xUnits);
    m_root.putText(m_varX, "axis", "X");
    m_varY = m_root.defineVar(kVarY, NC_DOUBLE, {*dimY});
    m_root.putText(m_varY, "standard_name", axes.yStandardName);
    m_root.putText(m_varY, "long_name", "y of cell centres");
    m_root.putText(m_varY, "units", axes.yUnits);
    m_root.putText(m_varY, "axis", "Y");
    m_varZBase = m_root.defineVar(kVarZBase, NC_DOUBLE, {});
    m_root.putText(m_varZBase, "long_name", "base height of every stack above the vertical datum");
    m_root.putText(m_varZBase, "units", "m");
    m_root.putText(m_varZBase, "positive", "up");
    m_hasCrs = !grid.srs.empty();
    if (!m_hasCrs) return;
    m_varCrs = m_root.defineVar(kVarCrs, NC_INT, {});
    m_root.putText(m_varCrs, "long_name", "coordinate reference system");
    m_root.putText(m_varCrs, kAttSrsId, grid.srs);
    if (auto code = epsgCode(grid.srs); code >= 0) m_root.putInt(m_varCrs, "epsg_code", code);
    putCfGridMapping(m_root.file(), m_varCrs, grid.srs);
}

void HeaderWriter::defineMaterials() {
    m_dimMaterial = m_root.defineDim(kDimMaterial, m_header.materials.size());
    int dimRgb = m_root.defineDim(kDimRgb, 3);
    m_varId = m_root.defineVar(kVarMaterialId, NC_USHORT, {m_dimMaterial});
    m_root.putText(m_varId, "long_name", "material id, the value of material(interval)");
    std::vector<std::string> names, codes;
    for (const auto& m : m_header.materials.entries()) {
        names.push_back(m.name);
        codes.push_back(m.code);
    }
    // Fixed-length char arrays, not NC_STRING: see NetcdfText.hpp.
    m_varName = defineStrings(m_root.file(), kVarMaterialName, m_dimMaterial, names);
    m_root.putText(m_varName, "long_name", "material name");
    m_varCode = defineStrings(m_root.file(), kVarMaterialCode, m_dimMaterial, codes);
    m_root.putText(m_varCode, "long_name", "material code in the source data");
    m_varColor = m_root.defineVar(kVarMaterialColor, NC_UBYTE, {m_dimMaterial, dimRgb});
    m_root.putText(m_varColor, "long_name", "material display colour, sRGB 0-255");
    m_varHasColor = m_root.defineVar(kVarMaterialHasColor, NC_BYTE, {m_dimMaterial});
    m_root.putText(m_varHasColor, "long_name",
                   "1 if material_color is set, 0 if the colour is unknown");
    const signed char flags[2] = {0, 1};
    m_root.file().check(
        nc_put_att_schar(m_root.id(), m_varHasColor, "flag_values", NC_BYTE, 2, flags),
        "cannot write attribute flag_values");
    m_root.putText(m_varHasColor, "flag_meanings", "no_colour has_colour");
}

void HeaderWriter::pointToCrs(int var) const {
    if (m_hasCrs) m_root.putText(var, "grid_mapping", kVarCrs);
}

void HeaderWriter::putMaterialFlags(const NcGroupWriter& group, int var,
                                    std::optional<MaterialId> star) const {
    const auto& entries = m_header.materials.entries();
    std::vector<unsigned short> ids(entries.size());
    std::string meanings;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        ids[k] = static_cast<unsigned short>(k);
        if (k) meanings += ' ';
        meanings += cfFlagWord(entries[k].name, k);
    }
    if (star) {
        ids.push_back(*star);
        meanings += " star_interval";
    }
    group.file().check(
        nc_put_att_ushort(group.id(), var, "flag_values", NC_USHORT, ids.size(), ids.data()),
        "cannot write attribute flag_values");
    group.putText(var, "flag_meanings", meanings);
}

int HeaderWriter::defineCellFlags() const {
    const int var = m_root.defineArray(kVarCellFlags, NC_UBYTE, m_dimCell,
                                       m_header.grid.cellCount());
    m_root.putText(var, "long_name", "per-cell flags");
    const unsigned char mask = kCellFlagBorehole;
    m_root.file().check(nc_put_att_uchar(m_root.id(), var, "flag_masks", NC_UBYTE, 1, &mask),
                        "cannot write attribute flag_masks");
    m_root.putText(var, "flag_meanings", "borehole");
    pointToCrs(var);
    return var;
}

void HeaderWriter::write() const {
    const Grid2D& grid = m_header.grid;
    const NetcdfFile& file = m_root.file();
    const int id = m_root.id();
    std::vector<double> xs(grid.nx), ys(grid.ny);
    for (std::uint32_t i = 0; i < grid.nx; ++i) xs[i] = grid.centreX(i);
    for (std::uint32_t j = 0; j < grid.ny; ++j) ys[j] = grid.centreY(j);
    file.check(nc_put_var_double(id, m_varX, xs.data()), "cannot write variable x");
    file.check(nc_put_var_double(id, m_varY, ys.data()), "cannot write variable y");
    double zBase = m_header.zBase;
    file.check(nc_put_var_double(id, m_varZBase, &zBase), "cannot write variable z_base");
    if (m_hasCrs) {
        int zero = 0;
        file.check(nc_put_var_int(id, m_varCrs, &zero), "cannot write variable crs");
    }
    const auto& entries = m_header.materials.entries();
    const std::size_t n = entries.size();
    std::vector<unsigned short> ids(n);
    std::vector<std::string> names(n), codes(n);
    std::vector<unsigned char> colours(3 * n, 0);
    std::vector<signed char> hasColour(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        ids[k] = static_cast<unsigned short>(k);
        names[k] = entries[k].name;
        codes[k] = entries[k].code;
        if (const auto& c = entries[k].colour) {
            colours[3 * k] = c->r;
            colours[3 * k + 1] = c->g;
            colours[3 * k + 2] = c->b;
            hasColour[k] = 1;
        }
    }
    file.check(nc_put_var_ushort(id, m_varId, ids.data()), "cannot write material_id");
    putStrings(file, m_varName, names);
    putStrings(file, m_varCode, codes);
    file.check(nc_put_var_uchar(id, m_varColor, colours.data()), "cannot write material_color");
    file.check(nc_put_var_schar(id, m_varHasColor, hasColour.data()),
               "cannot write material_has_color");
}

namespace {

class HeaderReader {
  public:
    explicit HeaderReader(const NcGroupReader& root) : m_root(root), m_file(root.file()) {}
    void checkFormat(const FileFormat& format) const;
    Grid2D readGrid() const;
    double readZBase() const;
    MaterialTable readMaterials() const;
    std::optional<VoxelSource> readVoxelSource() const;

  private:
    void checkCentres(const char* name, std::size_t count, double origin, double step) const;
    int requireText(const std::string& name) const;
    const NcGroupReader& m_root;
    const NetcdfFile& m_file;
};

void HeaderReader::checkFormat(const FileFormat& f) const {
    auto format = m_file.textAttribute(NC_GLOBAL, kAttFormat);
    if (format != f.name)
        m_root.layoutError(std::string("not a Strata ") + f.kind + " file: global attribute " +
                           kAttFormat + (format ? " is '" + *format + "'" : " is missing") +
                           ", expected '" + f.name + "'");
    auto version = m_file.numberAttribute(NC_GLOBAL, kAttFormatVersion);
    const std::string supported = std::to_string(f.version);
    if (!version || version->size() != 1)
        m_root.layoutError("global attribute " + std::string(kAttFormatVersion) +
                           " is missing or not one integer; expected " + supported);
    if ((*version)[0] != f.version)
        throw UnsupportedError(m_root.where() + f.kind + " format version " +
                               std::to_string((*version)[0]) + " is not supported (this " +
                               "program reads version " + supported + "); use a newer Strata");
}

Grid2D HeaderReader::readGrid() const {
    Grid2D grid;
    grid.x0 = m_root.doubleAttribute(NC_GLOBAL, "x0", "the west edge of column 0");
    grid.y0 = m_root.doubleAttribute(NC_GLOBAL, "y0", "the south edge of row 0");
    grid.dx = m_root.doubleAttribute(NC_GLOBAL, "dx", "the cell width along x");
    grid.dy = m_root.doubleAttribute(NC_GLOBAL, "dy", "the cell height along y");
    const std::size_t nx = m_root.requireDim(kDimX), ny = m_root.requireDim(kDimY);
    if (nx > UINT32_MAX || ny > UINT32_MAX)
        m_root.valueError("grid of " + std::to_string(nx) + " x " + std::to_string(ny) +
                          " cells is larger than 2^32 - 1 per axis");
    grid.nx = static_cast<std::uint32_t>(nx);
    grid.ny = static_cast<std::uint32_t>(ny);
    if (const std::size_t cells = m_root.requireDim(kDimCell); cells != grid.cellCount())
        m_root.layoutError("dimension 'cell' has length " + std::to_string(cells) +
                           ", expected x * y = " + std::to_string(grid.cellCount()));
    if (auto crs = m_file.findVar(kVarCrs)) {
        if (auto srs = m_file.textAttribute(*crs, kAttSrsId))
            grid.srs = *srs;
        else if (auto code = m_file.numberAttribute(*crs, "epsg_code"); code && code->size() == 1)
            grid.srs = "EPSG:" + std::to_string(static_cast<long long>((*code)[0]));
    }
    try {
        grid.validate();
    } catch (const ValueError& e) {
        m_root.valueError(e.what());
    }
    checkCentres(kVarX, grid.nx, grid.x0, grid.dx);
    checkCentres(kVarY, grid.ny, grid.y0, grid.dy);
    return grid;
}

void HeaderReader::checkCentres(const char* name, std::size_t count, double origin,
                                double step) const {
    // The grid comes from the global attributes; the CF coordinates other tools read must
    // agree with it (and reading them verifies their checksum).
    if (!m_file.findVar(name)) return; // optional: Strata reads the grid from the attributes
    const int var = m_root.requireVar(name, NC_DOUBLE, {name});
    const auto values = m_root.readColumn<double>(var, count);
    for (std::size_t k = 0; k < count; ++k) {
        const double expected = origin + (double(k) + 0.5) * step;
        if (!(std::fabs(values[k] - expected) <= 1e-6 * std::fabs(step)))
            m_root.valueError("variable '" + std::string(name) + "'[" + std::to_string(k) +
                              "] is " + std::to_string(values[k]) + ", not the cell centre " +
                              std::to_string(expected) + " that the global attributes give");
    }
}

double HeaderReader::readZBase() const {
    int var = m_root.requireVar(kVarZBase, NC_DOUBLE, {});
    double zBase = 0.0;
    m_file.checkRead(nc_get_var_double(m_root.id(), var, &zBase), var);
    return zBase;
}

int HeaderReader::requireText(const std::string& name) const {
    // Files written before the switch to char arrays hold variable-length strings: both
    // read. (Older Strata builds refuse the char arrays with a message naming the variable.)
    auto var = m_file.findVar(name);
    if (var && m_file.varType(*var) == NC_STRING)
        return m_root.requireVar(name, NC_STRING, {kDimMaterial});
    return m_root.requireVar(name, NC_CHAR, {kDimMaterial, name + kStrlenSuffix});
}

MaterialTable HeaderReader::readMaterials() const {
    const std::size_t n = m_root.requireDim(kDimMaterial);
    if (n == 0 || n > std::size_t(std::numeric_limits<MaterialId>::max()) + 1)
        m_root.valueError("dimension '" + std::string(kDimMaterial) + "' has length " +
                          std::to_string(n) + "; a material table has 1 to 65536 entries");
    const std::vector<std::string> dim = {kDimMaterial};
    auto ids = m_root.readColumn<unsigned short>(m_root.requireVar(kVarMaterialId, NC_USHORT, dim),
                                                 n);
    auto names = readStrings(m_file, requireText(kVarMaterialName), n);
    auto codes = readStrings(m_file, requireText(kVarMaterialCode), n);
    if (const std::size_t rgb = m_root.requireDim(kDimRgb); rgb != 3)
        m_root.layoutError("dimension 'rgb' has length " + std::to_string(rgb) + "; expected 3");
    auto colours = m_root.readColumn<unsigned char>(
        m_root.requireVar(kVarMaterialColor, NC_UBYTE, {kDimMaterial, kDimRgb}), 3 * n);
    auto hasColour =
        m_root.readColumn<signed char>(m_root.requireVar(kVarMaterialHasColor, NC_BYTE, dim), n);
    MaterialTable table;
    for (std::size_t k = 0; k < n; ++k) {
        if (ids[k] != k)
            m_root.layoutError("material_id[" + std::to_string(k) + "] is " +
                               std::to_string(ids[k]) + "; expected the ids 0 to " +
                               std::to_string(n - 1) + " in order");
        if (hasColour[k] != 0 && hasColour[k] != 1)
            m_root.layoutError("material_has_color[" + std::to_string(k) + "] is " +
                               std::to_string(hasColour[k]) + "; expected 0 or 1");
        Material m{names[k], codes[k], std::nullopt};
        if (hasColour[k]) m.colour = Rgb{colours[3 * k], colours[3 * k + 1], colours[3 * k + 2]};
        if (k == 0)
            table.set(0, std::move(m));
        else
            table.add(std::move(m));
    }
    return table;
}

std::optional<VoxelSource> HeaderReader::readVoxelSource() const {
    auto dz = m_file.numberAttribute(NC_GLOBAL, kAttVoxelDz);
    if (!dz) return std::nullopt;
    if (dz->size() != 1) m_root.layoutError("global attribute voxel_source_dz is not one number");
    auto type = m_file.textAttribute(NC_GLOBAL, kAttVoxelType);
    if (!type)
        m_root.layoutError("global attribute voxel_source_type is missing; expected a voxel "
                           "type name such as \"uint8\" next to voxel_source_dz");
    VoxelSource source;
    source.dz = (*dz)[0];
    try {
        source.type = parseVoxelType(*type);
    } catch (const ValueError& e) {
        m_root.valueError(std::string("global attribute voxel_source_type: ") + e.what());
    }
    if (auto nz = m_root.integerAttribute(NC_GLOBAL, kAttVoxelNz)) {
        if (*nz < 0 || *nz > UINT32_MAX)
            m_root.valueError("global attribute voxel_source_nz = " + std::to_string(*nz) +
                              " is not a layer count 0 to 2^32 - 1");
        source.nz = static_cast<std::uint32_t>(*nz);
    }
    source.nodata = m_root.integerAttribute(NC_GLOBAL, kAttVoxelNodata);
    return source;
}
} // namespace

Header readHeader(const NcGroupReader& root, const FileFormat& format,
                  const std::function<void(const Grid2D&)>& checkSizes) {
    HeaderReader reader(root);
    reader.checkFormat(format);
    Header header;
    header.grid = reader.readGrid();
    header.zBase = reader.readZBase();
    if (checkSizes) checkSizes(header.grid);
    header.materials = reader.readMaterials();
    header.voxelSource = reader.readVoxelSource();
    return header;
}

void checkDeflateLevel(int level, const std::string& where) {
    if (level < 0 || level > 9)
        throw ValueError(where + "deflate level " + std::to_string(level) + " is not in 0-9");
}

void writeNetcdf4Atomically(const std::filesystem::path& path,
                            const std::function<void(NetcdfFile&)>& body) {
    AtomicFile out(path);
    {
        auto file = NetcdfFile::createNetcdf4(out.tempPath(), path);
        // Every value is written, so prefilling would only double the I/O.
        int oldFill = 0;
        file.check(nc_set_fill(file.id(), NC_NOFILL, &oldFill), "cannot disable fill values");
        body(file);
        file.close();
    }
    out.commit();
}

std::optional<int> findCellFlags(const NcGroupReader& root) {
    auto var = root.file().findVar(kVarCellFlags);
    if (var) root.requireVar(kVarCellFlags, NC_UBYTE, {kDimCell});
    return var;
}

bool hasFormat(const std::filesystem::path& path, const char* formatName) {
    try {
        auto file = NetcdfFile::openRead(path);
        return file.textAttribute(NC_GLOBAL, kAttFormat) == std::string(formatName);
    } catch (const Error&) {
        return false;
    }
}

} // namespace strata::io::stacknc
