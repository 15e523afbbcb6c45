// Writer of QuadStack files (see QuadStackNetcdf.hpp): the stack file header in the root
// group, then one group per part of the QuadStack, every array checksummed and deflated;
// deterministic bytes (no timestamps).

#include "strata/io/netcdf/QuadStackNetcdf.hpp"

#include "io/netcdf/QuadStackNetcdfLayout.hpp"
#include "io/netcdf/StackNetcdfHeader.hpp"
#include "strata/util/Error.hpp"

#include <string>
#include <vector>

namespace strata::io {

namespace {
using namespace qsnc;
using quadstack::QuadStack;

const stacknc::FileFormat kQuadStackFormat{
    kFormatName, kFormatVersion, "QuadStack",
    "QuadStack of a layered geological volume (quadtree of gstacks)",
    "The root group holds the grid, z_base and the material_* table as a Strata stack file "
    "does, but no ragged arrays. Group 'tree' holds the quadtree, one value per node, root "
    "first: the root covers the x/y grid, and a node of w x h cells with children has 4 "
    "(south-west, south-east, north-west, north-east: split at (w + 1) / 2 and (h + 1) / 2) "
    "when w and h exceed 1, else 2 (split along the axis longer than 1); they are the nodes "
    "first_child, first_child + 1, ... (first_child = 0: a leaf). The gstack of a node is the "
    "entries [entry_begin, entry_begin + entry_count) of group 'gstacks', intervals bottom to "
    "top. Entry e has "
    "material(e) (65535: a *-interval, standing for the intervals the node's descendants hold) "
    "and its top in every cell of the node is the heightfield heightfield(e) of group "
    "'heightfields', metres above z_base, which covers the rectangle of node owner(h) (this "
    "node or an ancestor). Heightfields are stored in Strata's block codec: index(h) is the "
    "offset of heightfield h in words, step_m the vertical grid of the heights (0: float bits), "
    "block_size the block side. A cell's stack is read from the root down to its leaf."};

class QuadStackWriter {
  public:
    QuadStackWriter(const QuadStack& qs, NetcdfFile& file, const QuadStackNetcdfWriteOptions& o)
        : m_qs(qs), m_options(o), m_root(file.group(file.id()), o.deflateLevel),
          m_headerData{qs.grid(), qs.zBase(), qs.materials(), qs.voxelSource()},
          m_header(m_root, m_headerData) {}

    /// Define groups, dimensions, variables and attributes, then leave define mode.
    void define();
    /// Write every variable, reporting progress.
    void write();

  private:
    void defineTree();
    void defineGstacks();
    void defineHeightfields();
    void writeColumn(const NcGroupWriter& group, int var, const void* data, std::size_t count,
                     std::size_t valueBytes) {
        group.writeColumn(var, data, count, valueBytes, [this](std::uint64_t values) {
            m_done += values;
            reportProgress(m_options.progress, "writing",
                           m_total ? double(m_done) / double(m_total) : 1.0);
        });
    }

    const QuadStack& m_qs;
    const QuadStackNetcdfWriteOptions& m_options;
    NcGroupWriter m_root;
    stacknc::Header m_headerData;
    stacknc::HeaderWriter m_header;
    std::optional<NcGroupWriter> m_tree, m_gstacks, m_heightfields;
    int m_varFlags = -1;
    std::vector<int> m_varNode;
    int m_varMaterial = -1, m_varHeightfield = -1;
    int m_varIndex = -1, m_varOwner = -1, m_varWords = -1;
    std::uint64_t m_total = 0, m_done = 0;
};

void QuadStackWriter::define() {
    m_header.define(kQuadStackFormat);
    if (!m_qs.cellFlags().empty()) m_varFlags = m_header.defineCellFlags();
    defineTree();
    defineGstacks();
    defineHeightfields();
    m_root.file().check(nc_enddef(m_root.id()), "cannot finish the file header");
}

void QuadStackWriter::defineTree() {
    m_tree.emplace(m_root.defineGroup(kGroupTree));
    const std::size_t n = m_qs.nodes().size();
    const int dim = m_tree->defineDim(kDimNode, n);
    for (const NodeField& f : kNodeFields) {
        const int var = m_tree->defineArray(f.name, NC_UINT, dim, n);
        m_tree->putText(var, "long_name", f.longName);
        m_varNode.push_back(var);
    }
}

void QuadStackWriter::defineGstacks() {
    m_gstacks.emplace(m_root.defineGroup(kGroupGstacks));
    const std::size_t n = m_qs.entryMaterials().size();
    const int dim = m_gstacks->defineDim(kDimEntry, n);
    m_varMaterial = m_gstacks->defineArray(kVarEntryMaterial, NC_USHORT, dim, n);
    m_gstacks->putText(m_varMaterial, "long_name",
                       "material of the gstack entry, an id of the root group's material "
                       "table, or 65535 for a *-interval");
    m_header.putMaterialFlags(*m_gstacks, m_varMaterial, quadstack::kStar);
    m_varHeightfield = m_gstacks->defineArray(kVarEntryHeightfield, NC_UINT, dim, n);
    m_gstacks->putText(m_varHeightfield, "long_name",
                       "heightfield holding the top of the entry, an index of group "
                       "heightfields");
}

void QuadStackWriter::defineHeightfields() {
    m_heightfields.emplace(m_root.defineGroup(kGroupHeightfields));
    const auto& pool = m_qs.heightfields();
    const NcGroupWriter& g = *m_heightfields;
    g.putDouble(NC_GLOBAL, kAttStep, pool.step());
    g.putInt(NC_GLOBAL, kAttBlockSize, pool.blockSize(), NC_UINT);
    const std::size_t count = pool.size(), words = pool.words().size();
    const int dim = g.defineDim(kDimHeightfield, count);
    const int dimWord = g.defineDim(kDimWord, words);
    m_varIndex = g.defineArray(kVarIndex, NC_UINT64, dim, count);
    g.putText(m_varIndex, "long_name", "offset of the heightfield's header in words");
    m_varOwner = g.defineArray(kVarOwner, NC_UINT, dim, count);
    g.putText(m_varOwner, "long_name", "node of group tree whose rectangle the heightfield covers");
    m_varWords = g.defineArray(kVarWords, NC_UINT, dimWord, words);
    g.putText(m_varWords, "long_name",
              "the heightfield pool: per heightfield a header, block descriptors, packed deltas");
}

void QuadStackWriter::write() {
    const auto nodes = m_qs.nodes();
    const auto& pool = m_qs.heightfields();
    m_total = nodes.size() * std::size(kNodeFields) + 2 * m_qs.entryMaterials().size() +
              2 * pool.size() + pool.words().size() + m_qs.cellFlags().size();
    reportProgress(m_options.progress, "writing", 0.0);
    m_header.write();
    if (m_varFlags >= 0)
        writeColumn(m_root, m_varFlags, m_qs.cellFlags().data(), m_qs.cellFlags().size(), 1);
    std::vector<std::uint32_t> field(nodes.size());
    for (std::size_t f = 0; f < std::size(kNodeFields); ++f) {
        for (std::size_t n = 0; n < nodes.size(); ++n) field[n] = nodes[n].*kNodeFields[f].member;
        writeColumn(*m_tree, m_varNode[f], field.data(), field.size(), sizeof(std::uint32_t));
    }
    writeColumn(*m_gstacks, m_varMaterial, m_qs.entryMaterials().data(),
                m_qs.entryMaterials().size(), sizeof(MaterialId));
    writeColumn(*m_gstacks, m_varHeightfield, m_qs.entryHeightfields().data(),
                m_qs.entryHeightfields().size(), sizeof(std::uint32_t));
    writeColumn(*m_heightfields, m_varIndex, pool.index().data(), pool.index().size(),
                sizeof(std::uint64_t));
    writeColumn(*m_heightfields, m_varOwner, m_qs.heightfieldOwners().data(),
                m_qs.heightfieldOwners().size(), sizeof(std::uint32_t));
    writeColumn(*m_heightfields, m_varWords, pool.words().data(), pool.words().size(),
                sizeof(std::uint32_t));
    if (m_done < m_total) reportProgress(m_options.progress, "writing", 1.0);
}

/// Refuse QuadStacks this layout cannot hold, before any file is touched.
void checkWritable(const QuadStack& qs, const std::filesystem::path& path,
                   const QuadStackNetcdfWriteOptions& options) {
    const std::string where = path.string() + ": cannot write QuadStack NetCDF: ";
    stacknc::checkDeflateLevel(options.deflateLevel, where);
    try {
        // A grid without cells has no x/y coordinates to write and reads back as an error.
        qs.grid().validate();
        qs.validate();
    } catch (const ValueError& e) {
        throw ValueError(where + e.what());
    }
}
} // namespace

void writeQuadStackNetcdf(const QuadStack& qs, const std::filesystem::path& path,
                          const QuadStackNetcdfWriteOptions& options) {
    checkWritable(qs, path, options);
    stacknc::writeNetcdf4Atomically(path, [&](NetcdfFile& file) {
        QuadStackWriter writer(qs, file, options);
        writer.define();
        writer.write();
    });
}

} // namespace strata::io
