// Reader of QuadStack files. Every group, variable, type and dimension is checked before any
// data is read, and every size is bounded by the file size before anything is allocated; the
// assembled QuadStack (and its heightfield pool) is validated, so a forged or damaged file
// fails with a message naming it and never makes a query read out of bounds.

#include "strata/io/netcdf/QuadStackNetcdf.hpp"

#include "io/common/InputLimits.hpp"
#include "io/netcdf/QuadStackNetcdfLayout.hpp"
#include "io/netcdf/StackNetcdfHeader.hpp"
#include "strata/util/Error.hpp"

#include <string>
#include <vector>

namespace strata::io {

namespace {
using namespace qsnc;
using quadstack::Node;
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
    std::vector<Node> readNodes() const;
    quadstack::HeightfieldPool readPool() const;

    NcGroupReader m_root;
    std::optional<NcGroupReader> m_tree, m_gstacks, m_heightfields;
    std::optional<int> m_varFlags;
    std::vector<int> m_varNode;
    int m_varMaterial = -1, m_varHeightfield = -1;
    int m_varIndex = -1, m_varOwner = -1, m_varWords = -1;
    std::size_t m_nodes = 0, m_entries = 0, m_count = 0, m_words = 0;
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
    for (const NodeField& f : kNodeFields)
        m_varNode.push_back(m_tree->requireVar(f.name, NC_UINT, {kDimNode}));
    m_gstacks.emplace(m_root.requireGroup(kGroupGstacks));
    m_entries = requireCount(*m_gstacks, kDimEntry);
    m_varMaterial = m_gstacks->requireVar(kVarEntryMaterial, NC_USHORT, {kDimEntry});
    m_varHeightfield = m_gstacks->requireVar(kVarEntryHeightfield, NC_UINT, {kDimEntry});
    m_heightfields.emplace(m_root.requireGroup(kGroupHeightfields));
    m_count = requireCount(*m_heightfields, kDimHeightfield);
    m_words = m_heightfields->requireDim(kDimWord);
    m_varIndex = m_heightfields->requireVar(kVarIndex, NC_UINT64, {kDimHeightfield});
    m_varOwner = m_heightfields->requireVar(kVarOwner, NC_UINT, {kDimHeightfield});
    m_varWords = m_heightfields->requireVar(kVarWords, NC_UINT, {kDimWord});
    // The decoded bytes the file must supply, before any of them is allocated.
    const std::uint64_t parts[] = {
        checkedProduct({m_nodes, sizeof(Node)}, "tree"),
        checkedProduct({m_entries, sizeof(MaterialId) + sizeof(std::uint32_t)}, "gstacks"),
        checkedProduct({m_count, sizeof(std::uint64_t) + sizeof(std::uint32_t)}, "heightfields"),
        checkedProduct({m_words, sizeof(std::uint32_t)}, "heightfield words"),
        m_varFlags ? grid.cellCount() : 0,
    };
    std::uint64_t bytes = 0;
    for (std::uint64_t p : parts) {
        if (bytes > UINT64_MAX - p) m_root.valueError("array sizes overflow 64 bits");
        bytes += p;
    }
    const std::string what = "the QuadStack arrays (" + std::to_string(m_nodes) + " nodes, " +
                             std::to_string(m_entries) + " entries, " + std::to_string(m_count) +
                             " heightfields of " + std::to_string(m_words) + " words)";
    checkDecodedSize(m_root.file().name(), bytes, m_root.compressed(), what.c_str());
}

std::vector<Node> QuadStackReader::readNodes() const {
    std::vector<Node> nodes(m_nodes);
    for (std::size_t f = 0; f < std::size(kNodeFields); ++f) {
        const auto values = m_tree->readColumn<std::uint32_t>(m_varNode[f], m_nodes);
        for (std::size_t n = 0; n < m_nodes; ++n) nodes[n].*kNodeFields[f].member = values[n];
    }
    return nodes;
}

quadstack::HeightfieldPool QuadStackReader::readPool() const {
    const NcGroupReader& g = *m_heightfields;
    const double step = g.doubleAttribute(NC_GLOBAL, kAttStep,
                                          "the vertical grid of the heights in metres (0: none)");
    const auto block = g.integerAttribute(NC_GLOBAL, kAttBlockSize);
    if (!block)
        g.layoutError("global attribute block_size is missing; expected the heightfield block "
                      "side, 1 to 64");
    if (*block < 1 || *block > 64)
        g.valueError("global attribute block_size = " + std::to_string(*block) +
                     " is not a block side 1 to 64");
    auto index = g.readColumn<std::uint64_t>(m_varIndex, m_count);
    auto words = g.readColumn<std::uint32_t>(m_varWords, m_words);
    try {
        return quadstack::HeightfieldPool::fromStorage(step, static_cast<std::uint32_t>(*block),
                                                       std::move(index), std::move(words));
    } catch (const ValueError& e) {
        g.valueError(e.what());
    }
}

QuadStack QuadStackReader::read() {
    stacknc::Header header =
        stacknc::readHeader(m_root, kQuadStackFormat, [&](const Grid2D& g) { checkLayout(g); });
    std::vector<Node> nodes = readNodes();
    auto material = m_gstacks->readColumn<MaterialId>(m_varMaterial, m_entries);
    auto heightfield = m_gstacks->readColumn<std::uint32_t>(m_varHeightfield, m_entries);
    auto owner = m_heightfields->readColumn<std::uint32_t>(m_varOwner, m_count);
    auto pool = readPool();
    try {
        QuadStack qs(std::move(header.grid), header.zBase, std::move(header.materials),
                     std::move(nodes), std::move(material), std::move(heightfield),
                     std::move(owner), std::move(pool));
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
