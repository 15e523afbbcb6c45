// Reader of the stack NetCDF layout. Every error names the file; sizes are bounded by what the
// file can hold before anything large is allocated, so forged headers fail cleanly.

#include "strata/io/netcdf/StackNetcdf.hpp"

#include "io/common/InputLimits.hpp"
#include "io/netcdf/StackNetcdfHeader.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace strata::io {

namespace {
using namespace stacknc;

/// Values per read of stack_size, so the int32 staging buffer stays small.
constexpr std::size_t kReadBlock = std::size_t(4) << 20;

/// What the stack reader expects of strata_format (title and comment are the writer's).
const FileFormat kStackFormat{kFormatName, kFormatVersion, "stack", "", ""};

class StackReader {
  public:
    StackReader(const std::filesystem::path& path, const StackNetcdfReadOptions& options)
        : m_options(options), m_root(NetcdfFile::openRead(path)) {}

    /// Read, assemble and validate the grid.
    StackGrid read();

  private:
    int id() const { return m_root.id(); }
    void checkSizes(std::uint64_t cells, std::uint64_t intervals, std::size_t properties) const;
    OffsetArray readOffsets(const Grid2D& grid, std::uint64_t intervals) const;
    std::vector<int> findProperties() const;

    StackNetcdfReadOptions m_options;
    NcGroupReader m_root;
};

void StackReader::checkSizes(std::uint64_t cells, std::uint64_t intervals,
                             std::size_t properties) const {
    // The decoded bytes the file must supply: stack_size (+ flags) per cell, material, top and
    // the properties per interval. HDF5-based files are compressed, classic ones are not.
    const std::uint64_t perInterval = sizeof(MaterialId) + sizeof(float) * (1 + properties);
    const std::uint64_t cellBytes = checkedProduct({cells, 5}, "cell arrays");
    const std::uint64_t intervalBytes = checkedProduct({intervals, perInterval}, "interval arrays");
    if (cellBytes > UINT64_MAX - intervalBytes) m_root.valueError("array sizes overflow 64 bits");
    const std::string what = "the stack arrays (" + std::to_string(cells) + " cells, " +
                             std::to_string(intervals) + " intervals)";
    checkDecodedSize(m_root.file().name(), cellBytes + intervalBytes, m_root.compressed(),
                     what.c_str());
}

OffsetArray StackReader::readOffsets(const Grid2D& grid, std::uint64_t intervals) const {
    int var = m_root.requireVar(kVarStackSize, NC_INT, {kDimCell});
    if (m_root.file().textAttribute(var, "sample_dimension") != std::string(kDimInterval))
        m_root.layoutError("variable 'stack_size' lacks the attribute sample_dimension = "
                           "\"interval\" of a CF contiguous ragged array count variable");
    const std::uint64_t cells = grid.cellCount();
    OffsetArray offsets(cells + 1, offsetWidthFor(intervals, m_options.narrowOffsetLimit));
    std::vector<int> block;
    std::uint64_t sum = 0;
    for (std::uint64_t start = 0; start < cells; start += kReadBlock) {
        const std::size_t count = std::min<std::uint64_t>(kReadBlock, cells - start);
        block.resize(count);
        const std::size_t first = start;
        m_root.file().checkRead(nc_get_vara_int(id(), var, &first, &count, block.data()), var);
        for (std::size_t k = 0; k < count; ++k) {
            auto c = grid.cellIndex(start + k);
            auto cell = "stack_size of cell (" + std::to_string(c.i) + ", " +
                        std::to_string(c.j) + ") is " + std::to_string(block[k]);
            if (block[k] < 0) m_root.valueError(cell + "; sizes cannot be negative");
            sum += std::uint64_t(block[k]);
            // Checked per cell so a forged size never indexes past the interval arrays.
            if (sum > intervals)
                m_root.valueError(cell + "; the stack sizes exceed the " +
                                  std::to_string(intervals) + " intervals of dimension 'interval'");
            offsets.set(start + k + 1, sum);
        }
    }
    if (sum != intervals)
        m_root.valueError("stack_size sums to " + std::to_string(sum) +
                          " but dimension 'interval' has " + std::to_string(intervals) +
                          " intervals");
    return offsets;
}

std::vector<int> StackReader::findProperties() const {
    int nvars = 0;
    m_root.file().check(nc_inq_nvars(id(), &nvars), "cannot count the variables");
    std::vector<int> vars;
    // Variable ids follow definition order, which is the order of the property columns.
    for (int v = 0; v < nvars; ++v)
        if (m_root.file().textAttribute(v, kAttProperty)) {
            m_root.requireVar(m_root.file().varName(v), NC_FLOAT, {kDimInterval});
            vars.push_back(v);
        }
    return vars;
}

StackGrid StackReader::read() {
    std::uint64_t intervals = 0;
    int varMaterial = -1, varTop = -1;
    std::vector<int> propertyVars;
    std::optional<int> flagsVar;
    Header header = readHeader(m_root, kStackFormat, [&](const Grid2D& grid) {
        intervals = m_root.requireDim(kDimInterval);
        const std::vector<std::string> perInterval = {kDimInterval};
        varMaterial = m_root.requireVar(kVarMaterial, NC_USHORT, perInterval);
        varTop = m_root.requireVar(kVarTop, NC_FLOAT, perInterval);
        propertyVars = findProperties();
        flagsVar = findCellFlags(m_root);
        checkSizes(grid.cellCount(), intervals, propertyVars.size());
    });

    OffsetArray offsets = readOffsets(header.grid, intervals);
    auto material = m_root.readColumn<MaterialId>(varMaterial, intervals);
    auto top = m_root.readColumn<float>(varTop, intervals);
    try {
        StackGrid result(std::move(header.grid), header.zBase, std::move(header.materials),
                         std::move(offsets), std::move(material), std::move(top));
        for (int var : propertyVars) {
            PropertyColumn column;
            column.name = *m_root.file().textAttribute(var, kAttProperty);
            column.unit = m_root.file().textAttribute(var, "units").value_or("");
            column.values = m_root.readColumn<float>(var, intervals);
            result.addProperty(std::move(column));
        }
        if (flagsVar)
            result.setCellFlags(m_root.readColumn<std::uint8_t>(*flagsVar, result.cellCount()));
        result.setVoxelSource(std::move(header.voxelSource));
        result.validate();
        return result;
    } catch (const ValueError& e) {
        // Core messages name the cell and interval; add the file.
        const std::string message = e.what();
        if (message.starts_with(m_root.where())) throw;
        m_root.valueError(message);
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

bool isStackNetcdf(const std::filesystem::path& path) { return hasFormat(path, kFormatName); }

} // namespace strata::io
