// Writer of the stack NetCDF layout (see StackNetcdf.hpp and DESIGN.md "Formats"): a CF-1.8
// contiguous ragged array, NetCDF-4 with deflate, deterministic bytes (no timestamps).

#include "strata/io/netcdf/StackNetcdf.hpp"

#include "io/common/NetcdfFile.hpp"
#include "io/netcdf/StackNetcdfHeader.hpp"
#include "io/netcdf/StackNetcdfLayout.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace strata::io {

namespace {
using namespace stacknc;

const FileFormat kStackFormat{
    kFormatName, kFormatVersion, "stack",
    "Stack-based representation of a layered geological volume (SBRT)",
    "Each cell (i, j) of the x/y grid holds a stack of intervals, cell = i + nx * j. Stacks are "
    "stored one after another as a CF contiguous ragged array: stack_size(cell) counts the "
    "intervals of each stack along the sample dimension 'interval'. Interval k of a stack spans "
    "(top[k-1], top[k]] metres above z_base, the first spans (z_base, z_base + top[0]]; "
    "material(interval) indexes the material_* table, id 0 = unknown."};

class StackWriter {
  public:
    StackWriter(const StackGrid& grid, NetcdfFile& file, const StackNetcdfWriteOptions& options)
        : m_grid(grid), m_progress(options.progress),
          m_root(file.group(file.id()), options.deflateLevel),
          m_headerData{grid.grid(), grid.zBase(), grid.materials(), grid.voxelSource()},
          m_header(m_root, m_headerData) {}

    /// Define dimensions, variables and attributes, then leave define mode.
    void define() {
        m_header.defineGlobals(kStackFormat);
        m_header.defineGridDims();
        // nc_def_dim takes length 0 as NC_UNLIMITED: a model without intervals gets an
        // unlimited interval dimension holding 0 records, which readers see as length 0.
        m_dimInterval = m_root.defineDim(kDimInterval, m_grid.intervalCount());
        m_header.defineGridVars();
        m_header.defineMaterials();
        defineStacks();
        m_root.file().check(nc_enddef(m_root.id()), "cannot finish the file header");
    }

    /// Write every variable; the big arrays in blocks, reporting progress.
    void write();

  private:
    int id() const { return m_root.id(); }
    void defineStacks();
    void writeStackSizes();
    void writeColumn(int var, const void* data, std::size_t count, std::size_t valueBytes) {
        m_root.writeColumn(var, data, count, valueBytes, &m_progress);
    }

    const StackGrid& m_grid;
    WriteProgress m_progress;
    NcGroupWriter m_root;
    Header m_headerData;
    HeaderWriter m_header;
    int m_dimInterval = -1;
    int m_varStackSize = -1, m_varMaterial = -1, m_varTop = -1, m_varFlags = -1;
    std::vector<int> m_varProperties;
};

void StackWriter::defineStacks() {
    const std::size_t cells = m_grid.cellCount(), intervals = m_grid.intervalCount();
    m_varStackSize = m_root.defineArray(kVarStackSize, NC_INT, m_header.cellDim(), cells);
    m_root.putText(m_varStackSize, "long_name", "number of intervals in the stack of each cell");
    m_root.putText(m_varStackSize, "sample_dimension", kDimInterval);
    m_header.pointToCrs(m_varStackSize);
    m_varMaterial = m_root.defineArray(kVarMaterial, NC_USHORT, m_dimInterval, intervals);
    m_root.putText(m_varMaterial, "long_name", "material of interval");
    m_header.putMaterialFlags(m_root, m_varMaterial);
    m_header.pointToCrs(m_varMaterial);
    m_varTop = m_root.defineArray(kVarTop, NC_FLOAT, m_dimInterval, intervals);
    m_root.putText(m_varTop, "long_name", "top of interval, metres above z_base");
    m_root.putText(m_varTop, "units", "m");
    m_header.pointToCrs(m_varTop);
    std::vector<std::string> used;
    for (const auto& p : m_grid.properties()) {
        // Different names may sanitise to one variable name: number the later ones.
        std::string name = propertyVarName(p.name);
        for (int n = 2; std::find(used.begin(), used.end(), name) != used.end(); ++n)
            name = propertyVarName(p.name) + "_" + std::to_string(n);
        used.push_back(name);
        int var = m_root.defineArray(name, NC_FLOAT, m_dimInterval, intervals);
        m_root.putText(var, "long_name", p.name);
        m_root.putText(var, kAttProperty, p.name);
        if (!p.unit.empty()) m_root.putText(var, "units", p.unit);
        m_header.pointToCrs(var);
        m_varProperties.push_back(var);
    }
    if (!m_grid.cellFlags().empty()) m_varFlags = m_header.defineCellFlags();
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
        m_root.file().check(nc_put_vara_int(id(), m_varStackSize, &first, &count, block.data()),
                            "cannot write variable stack_size");
        m_progress.advance(count);
    }
}

void StackWriter::write() {
    const std::uint64_t cells = m_grid.cellCount(), intervals = m_grid.intervalCount();
    m_progress.start(cells * (m_grid.cellFlags().empty() ? 1 : 2) +
                     intervals * (2 + m_grid.properties().size()));
    m_header.write();
    writeStackSizes();
    writeColumn(m_varMaterial, m_grid.materialIds().data(), intervals, sizeof(MaterialId));
    writeColumn(m_varTop, m_grid.tops().data(), intervals, sizeof(float));
    for (std::size_t p = 0; p < m_varProperties.size(); ++p)
        writeColumn(m_varProperties[p], m_grid.properties()[p].values.data(), intervals,
                    sizeof(float));
    if (m_varFlags >= 0) writeColumn(m_varFlags, m_grid.cellFlags().data(), cells, 1);
    m_progress.finish();
}

/// Refuse grids this layout cannot hold, before any file is touched.
void checkWritable(const StackGrid& grid, const std::filesystem::path& path,
                   const StackNetcdfWriteOptions& options) {
    const std::string where = path.string() + ": cannot write stack NetCDF: ";
    checkDeflateLevel(options.deflateLevel, where);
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
    writeNetcdf4Atomically(path, [&](NetcdfFile& file) {
        StackWriter writer(grid, file, options);
        writer.define();
        writer.write();
    });
}

} // namespace strata::io
