// Reader of the stack NetCDF layout. Every error names the file; sizes are bounded by what the
// file can hold before anything large is allocated, so forged headers fail cleanly.

#include "strata/io/netcdf/StackNetcdf.hpp"

#include "io/common/InputLimits.hpp"
#include "io/common/NetcdfFile.hpp"
#include "io/common/NetcdfText.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace strata::io {

namespace {
using namespace stacknc;

/// Values per read of stack_size, so the int32 staging buffer stays small.
constexpr std::size_t kReadBlock = std::size_t(4) << 20;

std::string typeName(nc_type t) {
    switch (t) {
    case NC_BYTE: return "byte";
    case NC_CHAR: return "char";
    case NC_SHORT: return "short";
    case NC_INT: return "int";
    case NC_FLOAT: return "float";
    case NC_DOUBLE: return "double";
    case NC_UBYTE: return "ubyte";
    case NC_USHORT: return "ushort";
    case NC_UINT: return "uint";
    case NC_INT64: return "int64";
    case NC_UINT64: return "uint64";
    case NC_STRING: return "string";
    default: return "type " + std::to_string(t);
    }
}

bool isIntegerType(nc_type t) {
    return t == NC_BYTE || t == NC_SHORT || t == NC_INT || t == NC_UBYTE || t == NC_USHORT ||
           t == NC_UINT || t == NC_INT64 || t == NC_UINT64;
}

/// The declaration of a variable as CDL, for messages: "float top(interval)".
std::string declaration(const std::string& name, nc_type type,
                        const std::vector<std::string>& dims) {
    std::string s = typeName(type) + " " + name;
    if (dims.empty()) return s;
    s += "(";
    for (std::size_t k = 0; k < dims.size(); ++k) s += (k ? ", " : "") + dims[k];
    return s + ")";
}

class StackReader {
  public:
    StackReader(const std::filesystem::path& path, const StackNetcdfReadOptions& options)
        : m_path(path), m_options(options), m_file(NetcdfFile::openRead(path)) {}

    /// Read, assemble and validate the grid.
    StackGrid read();

  private:
    int id() const { return m_file.id(); }
    std::string where() const { return m_path.string() + ": "; }
    [[noreturn]] void layoutError(const std::string& what) const {
        throw ParseError(where() + what);
    }
    [[noreturn]] void valueError(const std::string& what) const {
        throw ValueError(where() + what);
    }
    void checkFormat() const;
    double globalDouble(const char* name, const char* meaning) const;
    std::size_t requireDim(const char* name) const;
    int requireVar(const std::string& name, nc_type type,
                   const std::vector<std::string>& dims) const;
    Grid2D readGrid() const;
    void checkCentres(const char* name, std::size_t count, double origin, double step) const;
    double readZBase() const;
    void checkSizes(std::uint64_t cells, std::uint64_t intervals, std::size_t properties) const;
    MaterialTable readMaterials() const;
    int requireText(const std::string& name) const;
    OffsetArray readOffsets(const Grid2D& grid, std::uint64_t intervals) const;
    std::vector<int> findProperties() const;
    std::optional<VoxelSource> readVoxelSource() const;
    std::optional<long long> integerAttribute(const char* name) const;
    void checkValueCount(int var, std::size_t count) const;
    /// A whole variable of `count` values (its type and dimension names checked by
    /// requireVar, so the bytes come back unconverted). The dimension lengths are checked
    /// here: nc_get_var fills as many values as the variable holds, whatever the buffer.
    template <class T> std::vector<T> readColumn(int var, std::size_t count) const {
        checkValueCount(var, count);
        std::vector<T> values(count);
        if (count)
            m_file.checkRead(nc_get_var(id(), var, values.data()), var);
        return values;
    }

    std::filesystem::path m_path;
    StackNetcdfReadOptions m_options;
    NetcdfFile m_file;
};

void StackReader::checkFormat() const {
    auto format = m_file.textAttribute(NC_GLOBAL, kAttFormat);
    if (format != kFormatName)
        layoutError("not a Strata stack file: global attribute " + std::string(kAttFormat) +
                    (format ? " is '" + *format + "'" : " is missing") + ", expected '" +
                    kFormatName + "'");
    auto version = m_file.numberAttribute(NC_GLOBAL, kAttFormatVersion);
    if (!version || version->size() != 1)
        layoutError("global attribute " + std::string(kAttFormatVersion) +
                    " is missing or not one integer; expected 1");
    if ((*version)[0] != kFormatVersion)
        throw UnsupportedError(where() + "stack format version " +
                               std::to_string((*version)[0]) + " is not supported (this " +
                               "program reads version 1); use a newer Strata");
}

double StackReader::globalDouble(const char* name, const char* meaning) const {
    auto value = m_file.numberAttribute(NC_GLOBAL, name);
    if (!value || value->size() != 1)
        layoutError("global attribute " + std::string(name) +
                    " is missing or not one number; expected a double, " + meaning);
    return (*value)[0];
}

std::size_t StackReader::requireDim(const char* name) const {
    auto dim = m_file.findDim(name);
    if (!dim) layoutError("dimension '" + std::string(name) + "' is missing");
    return m_file.dimLength(*dim);
}

int StackReader::requireVar(const std::string& name, nc_type type,
                            const std::vector<std::string>& dims) const {
    const std::string expected = "expected " + declaration(name, type, dims);
    auto var = m_file.findVar(name);
    if (!var) layoutError("variable '" + name + "' is missing; " + expected);
    std::vector<std::string> actual;
    for (int d : m_file.varDims(*var)) actual.push_back(m_file.dimName(d));
    nc_type actualType = m_file.varType(*var);
    if (actualType != type || actual != dims)
        layoutError("variable '" + name + "' is " + declaration(name, actualType, actual) + "; " +
                    expected);
    return *var;
}

void StackReader::checkValueCount(int var, std::size_t count) const {
    std::uint64_t values = 1;
    std::string shape;
    for (int d : m_file.varDims(var)) {
        const std::size_t n = m_file.dimLength(d);
        values = n != 0 && values > UINT64_MAX / n ? UINT64_MAX : values * n;
        shape += (shape.empty() ? "" : " x ") + m_file.dimName(d) + " = " + std::to_string(n);
    }
    if (values != count)
        layoutError("variable '" + m_file.varName(var) + "' has dimensions " + shape +
                    "; expected " + std::to_string(count) + " values");
}

int StackReader::requireText(const std::string& name) const {
    // Files written before the switch to char arrays hold variable-length strings: both
    // read. (Older Strata builds refuse the char arrays with a message naming the variable.)
    auto var = m_file.findVar(name);
    if (var && m_file.varType(*var) == NC_STRING) return requireVar(name, NC_STRING, {kDimMaterial});
    return requireVar(name, NC_CHAR, {kDimMaterial, name + kStrlenSuffix});
}

Grid2D StackReader::readGrid() const {
    Grid2D grid;
    grid.x0 = globalDouble("x0", "the west edge of column 0");
    grid.y0 = globalDouble("y0", "the south edge of row 0");
    grid.dx = globalDouble("dx", "the cell width along x");
    grid.dy = globalDouble("dy", "the cell height along y");
    const std::size_t nx = requireDim(kDimX), ny = requireDim(kDimY);
    if (nx > UINT32_MAX || ny > UINT32_MAX)
        valueError("grid of " + std::to_string(nx) + " x " + std::to_string(ny) +
                   " cells is larger than 2^32 - 1 per axis");
    grid.nx = static_cast<std::uint32_t>(nx);
    grid.ny = static_cast<std::uint32_t>(ny);
    if (requireDim(kDimCell) != grid.cellCount())
        layoutError("dimension 'cell' has length " + std::to_string(requireDim(kDimCell)) +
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
        valueError(e.what());
    }
    checkCentres(kVarX, grid.nx, grid.x0, grid.dx);
    checkCentres(kVarY, grid.ny, grid.y0, grid.dy);
    return grid;
}

void StackReader::checkCentres(const char* name, std::size_t count, double origin,
                               double step) const {
    // The grid comes from the global attributes; the CF coordinates other tools read must
    // agree with it (and reading them verifies their checksum).
    if (!m_file.findVar(name)) return; // optional: Strata reads the grid from the attributes
    const int var = requireVar(name, NC_DOUBLE, {name});
    const auto values = readColumn<double>(var, count);
    for (std::size_t k = 0; k < count; ++k) {
        const double expected = origin + (double(k) + 0.5) * step;
        if (!(std::fabs(values[k] - expected) <= 1e-6 * std::fabs(step)))
            valueError("variable '" + std::string(name) + "'[" + std::to_string(k) + "] is " +
                       std::to_string(values[k]) + ", not the cell centre " +
                       std::to_string(expected) + " that the global attributes give");
    }
}

double StackReader::readZBase() const {
    int var = requireVar(kVarZBase, NC_DOUBLE, {});
    double zBase = 0.0;
    m_file.checkRead(nc_get_var_double(id(), var, &zBase), var);
    return zBase;
}

void StackReader::checkSizes(std::uint64_t cells, std::uint64_t intervals,
                             std::size_t properties) const {
    // The decoded bytes the file must supply: stack_size (+ flags) per cell, material, top and
    // the properties per interval. HDF5-based files are compressed, classic ones are not.
    const std::uint64_t perInterval = sizeof(MaterialId) + sizeof(float) * (1 + properties);
    const std::uint64_t cellBytes = checkedProduct({cells, 5}, "cell arrays");
    const std::uint64_t intervalBytes = checkedProduct({intervals, perInterval}, "interval arrays");
    if (cellBytes > UINT64_MAX - intervalBytes) valueError("array sizes overflow 64 bits");
    const std::uint64_t bytes = cellBytes + intervalBytes;
    const int format = m_file.format();
    const bool compressed = format == NC_FORMAT_NETCDF4 || format == NC_FORMAT_NETCDF4_CLASSIC;
    const std::string what = "the stack arrays (" + std::to_string(cells) + " cells, " +
                             std::to_string(intervals) + " intervals)";
    checkDecodedSize(m_path, bytes, compressed, what.c_str());
}

MaterialTable StackReader::readMaterials() const {
    const std::size_t n = requireDim(kDimMaterial);
    if (n == 0 || n > std::size_t(std::numeric_limits<MaterialId>::max()) + 1)
        valueError("dimension '" + std::string(kDimMaterial) + "' has length " +
                   std::to_string(n) + "; a material table has 1 to 65536 entries");
    const std::vector<std::string> dim = {kDimMaterial};
    auto ids = readColumn<unsigned short>(requireVar(kVarMaterialId, NC_USHORT, dim), n);
    auto names = readStrings(m_file, requireText(kVarMaterialName), n);
    auto codes = readStrings(m_file, requireText(kVarMaterialCode), n);
    if (const std::size_t rgb = requireDim(kDimRgb); rgb != 3)
        layoutError("dimension 'rgb' has length " + std::to_string(rgb) + "; expected 3");
    auto colours = readColumn<unsigned char>(
        requireVar(kVarMaterialColor, NC_UBYTE, {kDimMaterial, kDimRgb}), 3 * n);
    auto hasColour = readColumn<signed char>(requireVar(kVarMaterialHasColor, NC_BYTE, dim), n);
    MaterialTable table;
    for (std::size_t k = 0; k < n; ++k) {
        if (ids[k] != k)
            layoutError("material_id[" + std::to_string(k) + "] is " + std::to_string(ids[k]) +
                        "; expected the ids 0 to " + std::to_string(n - 1) + " in order");
        if (hasColour[k] != 0 && hasColour[k] != 1)
            layoutError("material_has_color[" + std::to_string(k) + "] is " +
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

OffsetArray StackReader::readOffsets(const Grid2D& grid, std::uint64_t intervals) const {
    int var = requireVar(kVarStackSize, NC_INT, {kDimCell});
    if (m_file.textAttribute(var, "sample_dimension") != std::string(kDimInterval))
        layoutError("variable 'stack_size' lacks the attribute sample_dimension = \"interval\" "
                    "of a CF contiguous ragged array count variable");
    const std::uint64_t cells = grid.cellCount();
    OffsetArray offsets(cells + 1, offsetWidthFor(intervals, m_options.narrowOffsetLimit));
    std::vector<int> block;
    std::uint64_t sum = 0;
    for (std::uint64_t start = 0; start < cells; start += kReadBlock) {
        const std::size_t count = std::min<std::uint64_t>(kReadBlock, cells - start);
        block.resize(count);
        const std::size_t first = start;
        m_file.checkRead(nc_get_vara_int(id(), var, &first, &count, block.data()), var);
        for (std::size_t k = 0; k < count; ++k) {
            auto c = grid.cellIndex(start + k);
            auto cell = "stack_size of cell (" + std::to_string(c.i) + ", " +
                        std::to_string(c.j) + ") is " + std::to_string(block[k]);
            if (block[k] < 0) valueError(cell + "; sizes cannot be negative");
            sum += std::uint64_t(block[k]);
            // Checked per cell so a forged size never indexes past the interval arrays.
            if (sum > intervals)
                valueError(cell + "; the stack sizes exceed the " + std::to_string(intervals) +
                           " intervals of dimension 'interval'");
            offsets.set(start + k + 1, sum);
        }
    }
    if (sum != intervals)
        valueError("stack_size sums to " + std::to_string(sum) + " but dimension 'interval' has " +
                   std::to_string(intervals) + " intervals");
    return offsets;
}

std::vector<int> StackReader::findProperties() const {
    int nvars = 0;
    m_file.check(nc_inq_nvars(id(), &nvars), "cannot count the variables");
    std::vector<int> vars;
    // Variable ids follow definition order, which is the order of the property columns.
    for (int v = 0; v < nvars; ++v)
        if (m_file.textAttribute(v, kAttProperty)) {
            requireVar(m_file.varName(v), NC_FLOAT, {kDimInterval});
            vars.push_back(v);
        }
    return vars;
}

std::optional<VoxelSource> StackReader::readVoxelSource() const {
    auto dz = m_file.numberAttribute(NC_GLOBAL, kAttVoxelDz);
    if (!dz) return std::nullopt;
    if (dz->size() != 1) layoutError("global attribute voxel_source_dz is not one number");
    auto type = m_file.textAttribute(NC_GLOBAL, kAttVoxelType);
    if (!type)
        layoutError("global attribute voxel_source_type is missing; expected a voxel type name "
                    "such as \"uint8\" next to voxel_source_dz");
    VoxelSource source;
    source.dz = (*dz)[0];
    try {
        source.type = parseVoxelType(*type);
    } catch (const ValueError& e) {
        valueError(std::string("global attribute voxel_source_type: ") + e.what());
    }
    if (auto nz = integerAttribute(kAttVoxelNz)) {
        if (*nz < 0 || *nz > UINT32_MAX)
            valueError("global attribute voxel_source_nz = " + std::to_string(*nz) +
                       " is not a layer count 0 to 2^32 - 1");
        source.nz = static_cast<std::uint32_t>(*nz);
    }
    source.nodata = integerAttribute(kAttVoxelNodata);
    return source;
}

std::optional<long long> StackReader::integerAttribute(const char* name) const {
    nc_type type = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(id(), NC_GLOBAL, name, &type, &len) != NC_NOERR) return std::nullopt;
    if (!isIntegerType(type) || len != 1)
        layoutError("global attribute " + std::string(name) + " is " + typeName(type) +
                    (len == 1 ? "" : " x " + std::to_string(len)) + "; expected one integer");
    long long value = 0;
    m_file.check(nc_get_att_longlong(id(), NC_GLOBAL, name, &value),
                 std::string("cannot read attribute ") + name);
    return value;
}

StackGrid StackReader::read() {
    checkFormat();
    Grid2D grid = readGrid();
    const double zBase = readZBase();
    const std::uint64_t intervals = requireDim(kDimInterval);
    const std::vector<std::string> perInterval = {kDimInterval};
    const int varMaterial = requireVar(kVarMaterial, NC_USHORT, perInterval);
    const int varTop = requireVar(kVarTop, NC_FLOAT, perInterval);
    const auto propertyVars = findProperties();
    auto flagsVar = m_file.findVar(kVarCellFlags);
    if (flagsVar) requireVar(kVarCellFlags, NC_UBYTE, {kDimCell});
    checkSizes(grid.cellCount(), intervals, propertyVars.size());

    MaterialTable materials = readMaterials();
    OffsetArray offsets = readOffsets(grid, intervals);
    auto material = readColumn<MaterialId>(varMaterial, intervals);
    auto top = readColumn<float>(varTop, intervals);
    try {
        StackGrid result(std::move(grid), zBase, std::move(materials), std::move(offsets),
                         std::move(material), std::move(top));
        for (int var : propertyVars) {
            PropertyColumn column;
            column.name = *m_file.textAttribute(var, kAttProperty);
            column.unit = m_file.textAttribute(var, "units").value_or("");
            column.values = readColumn<float>(var, intervals);
            result.addProperty(std::move(column));
        }
        if (flagsVar) result.setCellFlags(readColumn<std::uint8_t>(*flagsVar, result.cellCount()));
        result.setVoxelSource(readVoxelSource());
        result.validate();
        return result;
    } catch (const ValueError& e) {
        // Core messages name the cell and interval; add the file.
        const std::string message = e.what();
        if (message.starts_with(where())) throw;
        valueError(message);
    }
}
} // namespace

StackGrid readStackNetcdf(const std::filesystem::path& path) {
    return readStackNetcdf(path, StackNetcdfReadOptions{});
}

StackGrid readStackNetcdf(const std::filesystem::path& path,
                          const StackNetcdfReadOptions& options) {
    return StackReader(path, options).read();
}

bool isStackNetcdf(const std::filesystem::path& path) {
    try {
        auto file = NetcdfFile::openRead(path);
        return file.textAttribute(NC_GLOBAL, kAttFormat) == std::string(kFormatName);
    } catch (const Error&) {
        return false;
    }
}

} // namespace strata::io
