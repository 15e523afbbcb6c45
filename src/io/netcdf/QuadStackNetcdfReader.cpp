// Reader of QuadStack files. Every group, variable, type and dimension is checked before any
// data is read, and every size is bounded by the file size before anything is allocated; the
// assembled QuadStack (and its heightfield pool) is validated, so a forged or damaged file
// fails with a message naming it and never makes a query read out of bounds.

#include "strata/io/netcdf/QuadStackNetcdf.hpp"

#include "io/common/InputLimits.hpp"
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

/// What the reader expects of strata_format (title and comment are the writer's).
const stacknc::FileFormat kQuadStackFormat{kFormatName, kFormatVersion, "QuadStack", "", ""};

class QuadStackReader {
  public:
    explicit QuadStackReader(const std::filesystem::path& path)
        : m_root(NetcdfFile::openRead(path)) {}

    /// Read, assemble and validate the QuadStack.
    QuadStack read();

  private:
    /// Find and check every group and variable, then bound the data they hold by the file.
    void checkLayout(const Grid2D& grid);
    std::size_t requireCount(const NcGroupReader& group, const char* dim) const;
    quadstack::HeightfieldPool readPool(const std::vector<quadstack::CellRect>& rects) const;

    NcGroupReader m_root;
    std::optional<NcGroupReader> m_tree, m_gstacks, m_heightfields;
    std::optional<int> m_varFlags;
    int m_varSplit = -1, m_varEntryCount = -1;
    int m_varMaterial = -1, m_varRef = -1;
    int m_varResiduals = -1;
    std::size_t m_nodes = 0, m_entries = 0, m_residualBytes = 0;
};

std::size_t QuadStackReader::requireCount(const NcGroupReader& group, const char* dim) const {
    // Nodes, entries and heightfields are referred to by 32-bit indices.
    const std::size_t n = group.requireDim(dim);
    if (n > UINT32_MAX)
        group.valueError("dimension '" + std::string(dim) + "' has length " + std::to_string(n) +
                         ", more than the 2^32 - 1 that 32-bit indices can refer to");
    return n;
}

void QuadStackReader::checkLayout(const Grid2D& grid) {
    m_varFlags = stacknc::findCellFlags(m_root);
    m_tree.emplace(m_root.requireGroup(kGroupTree));
    m_nodes = requireCount(*m_tree, kDimNode);
    m_varSplit = m_tree->requireVar(kVarSplit, NC_UBYTE, {kDimNode});
    m_varEntryCount = m_tree->requireVar(kVarEntryCount, NC_UINT, {kDimNode});
    m_gstacks.emplace(m_root.requireGroup(kGroupGstacks));
    m_entries = requireCount(*m_gstacks, kDimEntry);
    m_varMaterial = m_gstacks->requireVar(kVarEntryMaterial, NC_USHORT, {kDimEntry});
    m_varRef = m_gstacks->requireVar(kVarHeightfieldRef, NC_UINT, {kDimEntry});
    m_heightfields.emplace(m_root.requireGroup(kGroupHeightfields));
    m_residualBytes = m_heightfields->requireDim(kDimResidualByte);
    m_varResiduals = m_heightfields->requireVar(kVarResiduals, NC_UBYTE, {kDimResidualByte});
    // The decoded bytes the file must supply, before any of them is allocated (the
    // heightfields' values are bounded by the residual bytes once the tree is read).
    const std::uint64_t parts[] = {
        checkedProduct({m_nodes, 1 + sizeof(std::uint32_t)}, "tree"),
        checkedProduct({m_entries, sizeof(MaterialId) + sizeof(std::uint32_t)}, "gstacks"),
        m_residualBytes,
        m_varFlags ? grid.cellCount() : 0,
    };
    std::uint64_t bytes = 0;
    for (std::uint64_t p : parts) {
        if (bytes > UINT64_MAX - p) m_root.valueError("array sizes overflow 64 bits");
        bytes += p;
    }
    const std::string what = "the QuadStack arrays (" + std::to_string(m_nodes) + " nodes, " +
                             std::to_string(m_entries) + " entries, " +
                             std::to_string(m_residualBytes) + " heightfield residual bytes)";
    checkDecodedSize(m_root.file().name(), bytes, m_root.compressed(), what.c_str());
}

quadstack::HeightfieldPool
QuadStackReader::readPool(const std::vector<quadstack::CellRect>& rects) const {
    const NcGroupReader& g = *m_heightfields;
    const auto residuals = g.readColumn<std::uint8_t>(m_varResiduals, m_residualBytes);
    try {
        return poolFromResiduals(rects, residuals);
    } catch (const ValueError& e) {
        g.valueError(e.what());
    }
}

QuadStack QuadStackReader::read() {
    stacknc::Header header =
        stacknc::readHeader(m_root, kQuadStackFormat, [&](const Grid2D& g) { checkLayout(g); });
    CompactTree stored{m_tree->readColumn<std::uint8_t>(m_varSplit, m_nodes),
                       m_tree->readColumn<std::uint32_t>(m_varEntryCount, m_nodes),
                       m_gstacks->readColumn<std::uint32_t>(m_varRef, m_entries)};
    auto material = m_gstacks->readColumn<MaterialId>(m_varMaterial, m_entries);
    try {
        ExpandedTree tree = expandTree(header.grid.nx, header.grid.ny, stored, m_entries);
        auto pool = readPool(tree.ownerRect);
        QuadStack qs(std::move(header.grid), header.zBase, std::move(header.materials),
                     std::move(tree.nodes), std::move(material), std::move(tree.entryHeightfield),
                     std::move(tree.heightfieldOwner), std::move(pool));
        if (m_varFlags)
            qs.setCellFlags(m_root.readColumn<std::uint8_t>(*m_varFlags, qs.cellCount()));
        qs.setVoxelSource(std::move(header.voxelSource));
        qs.validate();
        return qs;
    } catch (const ValueError& e) {
        // QuadStack messages name the node, entry or heightfield; add the file.
        const std::string message = e.what();
        if (message.starts_with(m_root.where())) throw;
        m_root.valueError(message);
    }
}
} // namespace

QuadStack readQuadStackNetcdf(const std::filesystem::path& path) {
    return QuadStackReader(path).read();
}

bool isQuadStackNetcdf(const std::filesystem::path& path) {
    return stacknc::hasFormat(path, kFormatName);
}

} // namespace strata::io
