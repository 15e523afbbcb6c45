// Writer of the stack NetCDF layout (see StackNetcdf.hpp and DESIGN.md "Formats"): a CF-1.8
// contiguous ragged array, NetCDF-4 with deflate, deterministic bytes (no timestamps).

#include "strata/io/netcdf/StackNetcdf.hpp"

#include "io/common/CfCrs.hpp"
#include "io/common/NetcdfFile.hpp"
#include "io/common/NetcdfText.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace strata::io {

namespace {
using namespace stacknc;

/// Values per HDF5 chunk of the long 1-D arrays: 2-4 MB, small enough for the default chunk
/// cache, large enough that deflate works well and the chunk index stays small.
constexpr std::size_t kChunkValues = std::size_t(1) << 20;
/// Values per write call: whole chunks, so every chunk is compressed once.
constexpr std::size_t kWriteBlock = 4 * kChunkValues;

const char* const kTitle = "Stack-based representation of a layered geological volume (SBRT)";
const char* const kComment =
    "Each cell (i, j) of the x/y grid holds a stack of intervals, cell = i + nx * j. Stacks are "
    "stored one after another as a CF contiguous ragged array: stack_size(cell) counts the "
    "intervals of each stack along the sample dimension 'interval'. Interval k of a stack spans "
    "(top[k-1], top[k]] metres above z_base, the first spans (z_base, z_base + top[0]]; "
    "material(interval) indexes the material_* table, id 0 = unknown.";

class StackWriter {
  public:
    StackWriter(const StackGrid& grid, NetcdfFile& file, const StackNetcdfWriteOptions& options)
        : m_grid(grid), m_file(file), m_options(options) {}

    /// Define dimensions, variables and attributes, then leave define mode.
    void define() {
        defineGlobals();
        defineGrid();
        defineMaterials();
        defineStacks();
        m_file.check(nc_enddef(m_file.id()), "cannot finish the file header");
    }

    /// Write every variable; the big arrays in blocks, reporting progress.
    void write();

  private:
    int id() const { return m_file.id(); }
    void putText(int var, const char* name, const std::string& value) {
        m_file.check(nc_put_att_text(id(), var, name, value.size(), value.c_str()),
                     std::string("cannot write attribute ") + name);
    }
    void putDouble(int var, const char* name, double value) {
        m_file.check(nc_put_att_double(id(), var, name, NC_DOUBLE, 1, &value),
                     std::string("cannot write attribute ") + name);
    }
    void putInt(int var, const char* name, long long value, nc_type type = NC_INT) {
        m_file.check(nc_put_att_longlong(id(), var, name, type, 1, &value),
                     std::string("cannot write attribute ") + name);
    }
    int defineDim(const char* name, std::size_t length) {
        int dim = -1;
        m_file.check(nc_def_dim(id(), name, length, &dim),
                     std::string("cannot define dimension ") + name);
        return dim;
    }
    int defineVar(const std::string& name, nc_type type, std::vector<int> dims) {
        int var = -1;
        m_file.check(nc_def_var(id(), name.c_str(), type, int(dims.size()), dims.data(), &var),
                     "cannot define variable " + name);
        m_file.checksum(var); // every array: damage after writing is an error, not data
        return var;
    }
    void compress(int var, std::size_t length);
    void pointToCrs(int var) {
        if (m_hasCrs) putText(var, "grid_mapping", kVarCrs);
    }
    void defineGlobals();
    void defineGrid();
    void defineMaterials();
    void defineStacks();
    void defineMaterialVar();
    void writeSmall();
    void writeMaterials();
    void writeStackSizes();
    void writeColumn(int var, const void* data, std::size_t count, std::size_t valueBytes);
    void advance(std::uint64_t values) {
        m_done += values;
        reportProgress(m_options.progress, "writing",
                       m_total ? double(m_done) / double(m_total) : 1.0);
    }

    const StackGrid& m_grid;
    NetcdfFile& m_file;
    const StackNetcdfWriteOptions& m_options;
    bool m_hasCrs = false;
    int m_dimCell = -1, m_dimInterval = -1, m_dimMaterial = -1;
    int m_varX = -1, m_varY = -1, m_varZBase = -1, m_varCrs = -1;
    int m_varId = -1, m_varName = -1, m_varCode = -1, m_varColor = -1, m_varHasColor = -1;
    int m_varStackSize = -1, m_varMaterial = -1, m_varTop = -1, m_varFlags = -1;
    std::vector<int> m_varProperties;
    std::uint64_t m_total = 0, m_done = 0;
};

void StackWriter::compress(int var, std::size_t length) {
    // A zero-length dimension cannot be chunked (chunk sizes must be > 0): leave it contiguous.
    if (length == 0) return;
    const std::size_t chunk = std::min(length, kChunkValues);
    m_file.check(nc_def_var_chunking(id(), var, NC_CHUNKED, &chunk), "cannot set chunking");
    if (m_options.deflateLevel > 0)
        m_file.check(nc_def_var_deflate(id(), var, 1, 1, m_options.deflateLevel),
                     "cannot set compression");
}

void StackWriter::defineGlobals() {
    const int g = NC_GLOBAL;
    putText(g, "Conventions", "CF-1.8");
    putText(g, "title", kTitle);
    putText(g, "comment", kComment);
    putText(g, kAttFormat, kFormatName);
    putInt(g, kAttFormatVersion, kFormatVersion);
    const Grid2D& grid = m_grid.grid();
    putDouble(g, "x0", grid.x0);
    putDouble(g, "y0", grid.y0);
    putDouble(g, "dx", grid.dx);
    putDouble(g, "dy", grid.dy);
    if (const auto& source = m_grid.voxelSource()) {
        putDouble(g, kAttVoxelDz, source->dz);
        putInt(g, kAttVoxelNz, source->nz, NC_UINT);
        putText(g, kAttVoxelType, std::string(voxelTypeName(source->type)));
        if (source->nodata) putInt(g, kAttVoxelNodata, *source->nodata, NC_INT64);
    }
}

void StackWriter::defineGrid() {
    const Grid2D& grid = m_grid.grid();
    int dimX = defineDim(kDimX, grid.nx);
    int dimY = defineDim(kDimY, grid.ny);
    m_dimCell = defineDim(kDimCell, m_grid.cellCount());
    // nc_def_dim takes length 0 as NC_UNLIMITED: a model without intervals gets an unlimited
    // interval dimension holding 0 records, which readers see as length 0 all the same.
    m_dimInterval = defineDim(kDimInterval, m_grid.intervalCount());
    const auto axes = cfHorizontalAxes(grid.srs);
    m_varX = defineVar(kVarX, NC_DOUBLE, {dimX});
    putText(m_varX, "standard_name", axes.xStandardName);
    putText(m_varX, "long_name", "x of cell centres");
    putText(m_varX, "units", axes.xUnits);
    putText(m_varX, "axis", "X");
    m_varY = defineVar(kVarY, NC_DOUBLE, {dimY});
    putText(m_varY, "standard_name", axes.yStandardName);
    putText(m_varY, "long_name", "y of cell centres");
    putText(m_varY, "units", axes.yUnits);
    putText(m_varY, "axis", "Y");
    m_varZBase = defineVar(kVarZBase, NC_DOUBLE, {});
    putText(m_varZBase, "long_name", "base height of every stack above the vertical datum");
    putText(m_varZBase, "units", "m");
    putText(m_varZBase, "positive", "up");
    m_hasCrs = !grid.srs.empty();
    if (!m_hasCrs) return;
    m_varCrs = defineVar(kVarCrs, NC_INT, {});
    putText(m_varCrs, "long_name", "coordinate reference system");
    putText(m_varCrs, kAttSrsId, grid.srs);
    if (auto code = epsgCode(grid.srs); code >= 0) putInt(m_varCrs, "epsg_code", code);
    putCfGridMapping(m_file, m_varCrs, grid.srs);
}

void StackWriter::defineMaterials() {
    m_dimMaterial = defineDim(kDimMaterial, m_grid.materials().size());
    int dimRgb = defineDim(kDimRgb, 3);
    m_varId = defineVar(kVarMaterialId, NC_USHORT, {m_dimMaterial});
    putText(m_varId, "long_name", "material id, the value of material(interval)");
    std::vector<std::string> names, codes;
    for (const auto& m : m_grid.materials().entries()) {
        names.push_back(m.name);
        codes.push_back(m.code);
    }
    // Fixed-length char arrays, not NC_STRING: see NetcdfText.hpp.
    m_varName = defineStrings(m_file, kVarMaterialName, m_dimMaterial, names);
    putText(m_varName, "long_name", "material name");
    m_varCode = defineStrings(m_file, kVarMaterialCode, m_dimMaterial, codes);
    putText(m_varCode, "long_name", "material code in the source data");
    m_varColor = defineVar(kVarMaterialColor, NC_UBYTE, {m_dimMaterial, dimRgb});
    putText(m_varColor, "long_name", "material display colour, sRGB 0-255");
    m_varHasColor = defineVar(kVarMaterialHasColor, NC_BYTE, {m_dimMaterial});
    putText(m_varHasColor, "long_name", "1 if material_color is set, 0 if the colour is unknown");
    const signed char flags[2] = {0, 1};
    m_file.check(nc_put_att_schar(id(), m_varHasColor, "flag_values", NC_BYTE, 2, flags),
                 "cannot write attribute flag_values");
    putText(m_varHasColor, "flag_meanings", "no_colour has_colour");
}

void StackWriter::defineMaterialVar() {
    const std::size_t intervals = m_grid.intervalCount();
    m_varMaterial = defineVar(kVarMaterial, NC_USHORT, {m_dimInterval});
    compress(m_varMaterial, intervals);
    putText(m_varMaterial, "long_name", "material of interval");
    const auto& entries = m_grid.materials().entries();
    std::vector<unsigned short> ids(entries.size());
    std::string meanings;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        ids[k] = static_cast<unsigned short>(k);
        if (k) meanings += ' ';
        meanings += cfFlagWord(entries[k].name, k);
    }
    m_file.check(nc_put_att_ushort(id(), m_varMaterial, "flag_values", NC_USHORT, ids.size(),
                                   ids.data()),
                 "cannot write attribute flag_values");
    putText(m_varMaterial, "flag_meanings", meanings);
    pointToCrs(m_varMaterial);
}

void StackWriter::defineStacks() {
    const std::size_t cells = m_grid.cellCount(), intervals = m_grid.intervalCount();
    m_varStackSize = defineVar(kVarStackSize, NC_INT, {m_dimCell});
    compress(m_varStackSize, cells);
    putText(m_varStackSize, "long_name", "number of intervals in the stack of each cell");
    putText(m_varStackSize, "sample_dimension", kDimInterval);
    pointToCrs(m_varStackSize);
    defineMaterialVar();
    m_varTop = defineVar(kVarTop, NC_FLOAT, {m_dimInterval});
    compress(m_varTop, intervals);
    putText(m_varTop, "long_name", "top of interval, metres above z_base");
    putText(m_varTop, "units", "m");
    pointToCrs(m_varTop);
    std::vector<std::string> used;
    for (const auto& p : m_grid.properties()) {
        // Different names may sanitise to one variable name: number the later ones.
        std::string name = propertyVarName(p.name);
        for (int n = 2; std::find(used.begin(), used.end(), name) != used.end(); ++n)
            name = propertyVarName(p.name) + "_" + std::to_string(n);
        used.push_back(name);
        int var = defineVar(name, NC_FLOAT, {m_dimInterval});
        compress(var, intervals);
        putText(var, "long_name", p.name);
        putText(var, kAttProperty, p.name);
        if (!p.unit.empty()) putText(var, "units", p.unit);
        pointToCrs(var);
        m_varProperties.push_back(var);
    }
    if (m_grid.cellFlags().empty()) return;
    m_varFlags = defineVar(kVarCellFlags, NC_UBYTE, {m_dimCell});
    compress(m_varFlags, cells);
    putText(m_varFlags, "long_name", "per-cell flags");
    const unsigned char mask = kCellFlagBorehole;
    m_file.check(nc_put_att_uchar(id(), m_varFlags, "flag_masks", NC_UBYTE, 1, &mask),
                 "cannot write attribute flag_masks");
    putText(m_varFlags, "flag_meanings", "borehole");
    pointToCrs(m_varFlags);
}

void StackWriter::writeSmall() {
    const Grid2D& grid = m_grid.grid();
    std::vector<double> xs(grid.nx), ys(grid.ny);
    for (std::uint32_t i = 0; i < grid.nx; ++i) xs[i] = grid.centreX(i);
    for (std::uint32_t j = 0; j < grid.ny; ++j) ys[j] = grid.centreY(j);
    m_file.check(nc_put_var_double(id(), m_varX, xs.data()), "cannot write variable x");
    m_file.check(nc_put_var_double(id(), m_varY, ys.data()), "cannot write variable y");
    double zBase = m_grid.zBase();
    m_file.check(nc_put_var_double(id(), m_varZBase, &zBase), "cannot write variable z_base");
    if (m_hasCrs) {
        int zero = 0;
        m_file.check(nc_put_var_int(id(), m_varCrs, &zero), "cannot write variable crs");
    }
    writeMaterials();
}

void StackWriter::writeMaterials() {
    const auto& entries = m_grid.materials().entries();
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
    m_file.check(nc_put_var_ushort(id(), m_varId, ids.data()), "cannot write material_id");
    putStrings(m_file, m_varName, names);
    putStrings(m_file, m_varCode, codes);
    m_file.check(nc_put_var_uchar(id(), m_varColor, colours.data()),
                 "cannot write material_color");
    m_file.check(nc_put_var_schar(id(), m_varHasColor, hasColour.data()),
                 "cannot write material_has_color");
}

void StackWriter::writeStackSizes() {
    const std::uint64_t cells = m_grid.cellCount();
    const OffsetArray& offsets = m_grid.offsets();
    std::vector<int> block;
    for (std::uint64_t start = 0; start < cells; start += kWriteBlock) {
        const std::size_t count = std::min<std::uint64_t>(kWriteBlock, cells - start);
        block.resize(count);
        // Sizes were checked against kMaxStackSize before the file was created.
        for (std::size_t k = 0; k < count; ++k)
            block[k] = static_cast<int>(offsets[start + k + 1] - offsets[start + k]);
        const std::size_t first = start;
        m_file.check(nc_put_vara_int(id(), m_varStackSize, &first, &count, block.data()),
                     "cannot write variable stack_size");
        advance(count);
    }
}

void StackWriter::writeColumn(int var, const void* data, std::size_t count,
                              std::size_t valueBytes) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t start = 0; start < count; start += kWriteBlock) {
        const std::size_t n = std::min(kWriteBlock, count - start);
        // nc_put_vara writes memory of the variable's own type, so no conversion happens.
        m_file.check(nc_put_vara(id(), var, &start, &n, bytes + start * valueBytes),
                     "cannot write variable " + m_file.varName(var));
        advance(n);
    }
}

void StackWriter::write() {
    const std::uint64_t cells = m_grid.cellCount(), intervals = m_grid.intervalCount();
    m_total = cells * (m_grid.cellFlags().empty() ? 1 : 2) +
              intervals * (2 + m_grid.properties().size());
    reportProgress(m_options.progress, "writing", 0.0);
    writeSmall();
    writeStackSizes();
    writeColumn(m_varMaterial, m_grid.materialIds().data(), intervals, sizeof(MaterialId));
    writeColumn(m_varTop, m_grid.tops().data(), intervals, sizeof(float));
    for (std::size_t p = 0; p < m_varProperties.size(); ++p)
        writeColumn(m_varProperties[p], m_grid.properties()[p].values.data(), intervals,
                    sizeof(float));
    if (m_varFlags >= 0) writeColumn(m_varFlags, m_grid.cellFlags().data(), cells, 1);
    if (m_done < m_total) advance(m_total - m_done);
}

/// Refuse grids this layout cannot hold, before any file is touched.
void checkWritable(const StackGrid& grid, const std::filesystem::path& path,
                   const StackNetcdfWriteOptions& options) {
    const std::string where = path.string() + ": cannot write stack NetCDF: ";
    if (options.deflateLevel < 0 || options.deflateLevel > 9)
        throw ValueError(where + "deflate level " + std::to_string(options.deflateLevel) +
                         " is not in 0-9");
    try {
        grid.validate();
    } catch (const ValueError& e) {
        throw ValueError(where + e.what());
    }
    if (auto largest = grid.maxStackSize(); largest > kMaxStackSize)
        throw ValueError(where + "a stack has " + std::to_string(largest) +
                         " intervals, more than the 2147483647 the int32 stack_size can count");
}
} // namespace

void writeStackNetcdf(const StackGrid& grid, const std::filesystem::path& path,
                      const StackNetcdfWriteOptions& options) {
    checkWritable(grid, path, options);
    AtomicFile out(path);
    {
        auto file = NetcdfFile::createNetcdf4(out.tempPath(), path);
        // Every value is written, so prefilling would only double the I/O.
        int oldFill = 0;
        file.check(nc_set_fill(file.id(), NC_NOFILL, &oldFill), "cannot disable fill values");
        StackWriter writer(grid, file, options);
        writer.define();
        writer.write();
        file.close();
    }
    out.commit();
}

} // namespace strata::io
