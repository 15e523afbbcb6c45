// Writer of QuadStack files (see QuadStackNetcdf.hpp): the stack file header in the root
// group, then one group per part of the QuadStack, every array checksummed and deflated;
// deterministic bytes (no timestamps).

#include "strata/io/netcdf/QuadStackNetcdf.hpp"

#include "io/netcdf/QuadStackNetcdfCodec.hpp"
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
    "first: the root covers the x/y grid, and a node of w x h cells with split = 1 has 4 "
    "children (south-west, south-east, north-west, north-east: split at (w + 1) / 2 and "
    "(h + 1) / 2) when w and h exceed 1, else 2 (split along the axis longer than 1); children "
    "are numbered breadth first (those of the k-th splitting node follow those of the "
    "splitting nodes before it, from node 1). The gstack of a node is the next entry_count "
    "entries of group 'gstacks', intervals bottom to top, nodes in order. Entry e has "
    "material(e) (65535: a *-interval, standing for the intervals the node's descendants "
    "hold); its top in every cell of the node is a heightfield, metres above z_base: "
    "heightfield_ref(e) = 0 introduces the next heightfield (ids 0, 1, ... in entry order), "
    "which covers this node's rectangle; r > 0 reuses the heightfield of the r-th entry of the "
    "node's ancestors (the parent's entries bottom to top, then the grandparent's, ...). Group "
    "'heightfields' holds the byte stream residuals: the block size (1 byte), the vertical step "
    "step_m (little-endian double, 0: none), then per heightfield in id order a mode byte (0: "
    "integers n with height = float(n * step_m); 1: n is the float's order-preserving bit "
    "pattern, ~bits for negative floats, bits | 2^31 otherwise) and its n row by row (x "
    "fastest), each minus the MED prediction from the left (a), previous-row (b) and corner "
    "(c) values (first value 0, first row a, first column b, else min(a, b) if c >= max(a, b), "
    "max(a, b) if c <= min(a, b), a + b - c otherwise), zig-zag mapped (2r, or -2r - 1 for "
    "r < 0) and written in LEB128 (7 bits a byte, low first, high bit set on all but the "
    "last). A cell's stack is read from the root down to its leaf."};

class QuadStackWriter {
  public:
    QuadStackWriter(const QuadStack& qs, qsnc::CompactTree tree, NetcdfFile& file,
                    const QuadStackNetcdfWriteOptions& o)
        : m_qs(qs), m_progress(o.progress), m_root(file.group(file.id()), o.deflateLevel),
          m_headerData{qs.grid(), qs.zBase(), qs.materials(), qs.voxelSource()},
          m_header(m_root, m_headerData), m_compact(std::move(tree)),
          m_residuals(heightfieldResiduals(qs.heightfields())) {}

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
        group.writeColumn(var, data, count, valueBytes, &m_progress);
    }

    const QuadStack& m_qs;
    WriteProgress m_progress;
    NcGroupWriter m_root;
    stacknc::Header m_headerData;
    stacknc::HeaderWriter m_header;
    qsnc::CompactTree m_compact;
    std::vector<std::uint8_t> m_residuals;
    std::optional<NcGroupWriter> m_tree, m_gstacks, m_heightfields;
    int m_varFlags = -1;
    int m_varSplit = -1, m_varEntryCount = -1;
    int m_varMaterial = -1, m_varRef = -1;
    int m_varResiduals = -1;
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
    m_varSplit = m_tree->defineArray(kVarSplit, NC_UBYTE, dim, n);
    m_tree->putText(m_varSplit, "long_name", "1 if the node has children, 0 for a leaf");
    m_varEntryCount = m_tree->defineArray(kVarEntryCount, NC_UINT, dim, n);
    m_tree->putText(m_varEntryCount, "long_name",
                    "entries of the node's gstack (0: the node only routes)");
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
    m_varRef = m_gstacks->defineArray(kVarHeightfieldRef, NC_UINT, dim, n);
    m_gstacks->putText(m_varRef, "long_name",
                       "0: the entry introduces the next heightfield; else how many ids below "
                       "the next one the entry's heightfield is");
}

void QuadStackWriter::defineHeightfields() {
    m_heightfields.emplace(m_root.defineGroup(kGroupHeightfields));
    const NcGroupWriter& g = *m_heightfields;
    const int dimBytes = g.defineDim(kDimResidualByte, m_residuals.size());
    m_varResiduals = g.defineArray(kVarResiduals, NC_UBYTE, dimBytes, m_residuals.size());
    g.putText(m_varResiduals, "long_name",
              "block size, step (double); per heightfield its mode, then row by row the "
              "zig-zag LEB128 residuals of its integers against the MED predictor");
}

void QuadStackWriter::write() {
    const std::size_t nodes = m_compact.split.size(), entries = m_qs.entryMaterials().size();
    m_progress.start(2 * nodes + 2 * entries + m_residuals.size() + m_qs.cellFlags().size());
    m_header.write();
    if (m_varFlags >= 0)
        writeColumn(m_root, m_varFlags, m_qs.cellFlags().data(), m_qs.cellFlags().size(), 1);
    writeColumn(*m_tree, m_varSplit, m_compact.split.data(), nodes, 1);
    writeColumn(*m_tree, m_varEntryCount, m_compact.entryCount.data(), nodes,
                sizeof(std::uint32_t));
    writeColumn(*m_gstacks, m_varMaterial, m_qs.entryMaterials().data(), entries,
                sizeof(MaterialId));
    writeColumn(*m_gstacks, m_varRef, m_compact.heightfieldRef.data(), entries,
                sizeof(std::uint32_t));
    writeColumn(*m_heightfields, m_varResiduals, m_residuals.data(), m_residuals.size(), 1);
    m_progress.finish();
}

/// Refuse QuadStacks this layout cannot hold, before any file is touched; returns the
/// stored form of the tree.
qsnc::CompactTree checkWritable(const QuadStack& qs, const std::filesystem::path& path,
                                const QuadStackNetcdfWriteOptions& options) {
    const std::string where = path.string() + ": cannot write QuadStack NetCDF: ";
    stacknc::checkDeflateLevel(options.deflateLevel, where);
    try {
        // A grid without cells has no x/y coordinates to write and reads back as an error.
        qs.grid().validate();
        qs.validate();
        return compactTree(qs);
    } catch (const ValueError& e) {
        throw ValueError(where + e.what());
    }
}
} // namespace

void writeQuadStackNetcdf(const QuadStack& qs, const std::filesystem::path& path,
                          const QuadStackNetcdfWriteOptions& options) {
    qsnc::CompactTree tree = checkWritable(qs, path, options);
    stacknc::writeNetcdf4Atomically(path, [&](NetcdfFile& file) {
        QuadStackWriter writer(qs, std::move(tree), file, options);
        writer.define();
        writer.write();
    });
}

} // namespace strata::io
