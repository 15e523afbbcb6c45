#pragma once
/// @file QuadStack.hpp
/// @brief QuadStack (thesis chapter 5): the stacks of an SBR grouped into gstacks (rectangles
/// of stacks with one attribute sequence, each interval owning a heightfield) organised in a
/// quadtree whose internal nodes hold the intervals common to all their descendants, with
/// *-intervals standing for the rest and partial gstacks in the descendants (5.2.5).

#include "strata/core/StackGrid.hpp"
#include "strata/quadstack/HeightfieldCodec.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace strata::quadstack {

/// The material of a *-interval in a gstack (never a material of the model's table).
inline constexpr MaterialId kStar = 0xFFFF;

/// A rectangle of cells of the grid: a quadtree node's region. A w x h rectangle splits at
/// (w + 1) / 2 and (h + 1) / 2: into four children when both w and h exceed 1 (order:
/// south-west, south-east, north-west, north-east), into two along the axis longer than 1
/// otherwise; a 1 x 1 rectangle is never split.
struct CellRect {
    std::uint32_t x0 = 0;     ///< first column
    std::uint32_t y0 = 0;     ///< first row
    std::uint32_t width = 0;  ///< columns, cells
    std::uint32_t height = 0; ///< rows, cells
    /// Number of children when split: 4, 2, or 0 for a single cell.
    std::uint32_t childCount() const {
        return width > 1 && height > 1 ? 4 : width > 1 || height > 1 ? 2 : 0;
    }
    /// The rectangle of child c (c < childCount()).
    CellRect child(std::uint32_t c) const {
        const std::uint32_t wl = (width + 1) / 2, hl = (height + 1) / 2;
        const bool east = width > 1 && (height > 1 ? (c & 1) : c == 1);
        const bool north = height > 1 && (width > 1 ? (c & 2) : c == 1);
        return {east ? x0 + wl : x0, north ? y0 + hl : y0,
                width > 1 ? (east ? width - wl : wl) : width,
                height > 1 ? (north ? height - hl : hl) : height};
    }
    /// The child holding cell (i, j), which must be inside.
    std::uint32_t childAt(std::uint32_t i, std::uint32_t j) const {
        const bool east = i >= x0 + (width + 1) / 2, north = j >= y0 + (height + 1) / 2;
        if (width > 1 && height > 1) return std::uint32_t(east) + 2 * std::uint32_t(north);
        return std::uint32_t(width > 1 ? east : north);
    }
    /// True if cell (i, j) is inside.
    bool contains(std::uint32_t i, std::uint32_t j) const {
        return i >= x0 && i - x0 < width && j >= y0 && j - y0 < height;
    }
    friend bool operator==(const CellRect&, const CellRect&) = default;
};

/// A quadtree node: its gstack and its children. Its rectangle is not stored: it follows
/// from the root's (the grid) and the split rule of CellRect, so a node costs 12 bytes.
struct Node {
    std::uint32_t firstChild = 0; ///< index of the first child (children are consecutive, after
                                  ///< their parent); 0 for a leaf
    std::uint32_t entryBegin = 0; ///< first entry of the node's gstack
    std::uint32_t entryCount = 0; ///< entries of the node's gstack (0: the node only routes)
    /// True if the node has no children.
    bool isLeaf() const { return firstChild == 0; }
    friend bool operator==(const Node&, const Node&) = default;
};

/// Bytes of a QuadStack, broken down as thesis table 7.7.
struct QuadStackMemory {
    std::uint64_t treeBytes = 0;        ///< quadtree nodes
    std::uint64_t attributeBytes = 0;   ///< gstack entries: material and heightfield reference
    HeightfieldBytes heightfields;      ///< the heightfield pool
    std::uint64_t mipmapBytes = 0;      ///< min-max mipmaps (only built for direct rendering)
    std::uint64_t flagBytes = 0;        ///< per-cell flags
    /// Sum of all parts, bytes.
    std::uint64_t totalBytes() const {
        return treeBytes + attributeBytes + heightfields.total() + mipmapBytes + flagBytes;
    }
};

/// What a build did, for the report of `strata quadstack build`.
struct BuildStats {
    std::uint64_t leaves = 0;            ///< leaf gstacks after subdivision
    std::uint64_t propagated = 0;        ///< intervals moved up to an ancestor
    std::uint64_t matches = 0;           ///< sibling matchings run
    std::uint64_t heuristicMatches = 0;  ///< of those, not provably optimal (Progressive)
    std::uint64_t quantizedRemoved = 0;  ///< intervals thinner than the quantum, dropped
    double maxQuantizationErrorM = 0.0;  ///< largest |quantised - source| height, metres
    double seconds = 0.0;                ///< wall time of the build
};

/// Options of a build.
struct BuildOptions {
    std::uint32_t blockSize = 8;         ///< heightfield block side, values
    /// Quantisation step of heights, metres: 0 = lossless (heights stored exactly). With q > 0
    /// every top moves to the nearest multiple of q (error <= q/2; intervals thinner than
    /// that vanish) before the build.
    double quantumM = 0.0;
    /// Vertical grid the heights are stored on when lossless; 0 = the source voxel height if
    /// the model came from voxels, else the largest of 1, 0.5, 0.25, 0.1, 0.05, 0.01, 0.001 m
    /// on which every top lies, else none (float bits).
    double stepM = 0.0;
};

/// The QuadStack of a model: its grid, materials, z_base, tree, gstack entries and
/// heightfields. Immutable once built.
class QuadStack {
  public:
    QuadStack() = default;
    /// Assemble from parts (as read from a file); validate() checks them.
    QuadStack(Grid2D grid, double zBaseM, MaterialTable materials, std::vector<Node> nodes,
              std::vector<MaterialId> entryMaterial, std::vector<std::uint32_t> entryHeightfield,
              std::vector<std::uint32_t> heightfieldOwner, HeightfieldPool heightfields);

    /// The horizontal grid.
    const Grid2D& grid() const { return m_grid; }
    /// Base of every stack, metres above the vertical datum.
    double zBase() const { return m_zBase; }
    /// The materials.
    const MaterialTable& materials() const { return m_materials; }
    /// The quadtree, root first (empty for a grid without cells).
    std::span<const Node> nodes() const { return m_nodes; }
    /// The rectangle of every node, computed from the tree (for reports and tests).
    std::vector<CellRect> nodeRects() const;
    /// Material of every gstack entry (kStar for a *-interval).
    std::span<const MaterialId> entryMaterials() const { return m_entryMaterial; }
    /// Heightfield of every gstack entry (the top of the interval in each cell of its node).
    std::span<const std::uint32_t> entryHeightfields() const { return m_entryHeightfield; }
    /// The node whose rectangle each heightfield covers (an entry of a descendant reads the
    /// quadrant it needs).
    std::span<const std::uint32_t> heightfieldOwners() const { return m_heightfieldOwner; }
    /// The heightfield pool.
    const HeightfieldPool& heightfields() const { return m_heightfields; }
    /// Per-cell flags (empty or one CellFlag byte per cell).
    std::span<const std::uint8_t> cellFlags() const { return m_cellFlags; }
    /// Set the per-cell flags (ValueError unless empty or one per cell).
    void setCellFlags(std::vector<std::uint8_t> flags);
    /// The voxel grid the model came from, if any.
    const std::optional<VoxelSource>& voxelSource() const { return m_voxelSource; }
    /// Record the source voxel grid.
    void setVoxelSource(std::optional<VoxelSource> s) { m_voxelSource = std::move(s); }

    /// Number of cells (stacks).
    std::uint64_t cellCount() const { return m_grid.cellCount(); }
    /// Number of terminal intervals over all stacks (as many as the equivalent StackGrid has).
    std::uint64_t intervalCount() const;
    /// Number of terminal entries stored (intervals shared by many stacks counted once).
    std::uint64_t terminalEntryCount() const;
    /// Highest top over all stacks, metres above z_base.
    float maxTop() const;

    /// f_m(x, y, z) at a world point, unknown outside (thesis algorithm 2), O(log n + m).
    MaterialId sample(const Point3& p) const;
    /// f_m at cell (i, j) and height above z_base (metres).
    MaterialId sampleCell(std::uint32_t i, std::uint32_t j, double heightAboveBaseM) const;
    /// Height of entry `entry` at cell (i, j) of its node, metres above z_base.
    float entryHeight(std::uint32_t entry, std::uint32_t i, std::uint32_t j) const;
    /// f_m for many points, in parallel, each thread with an accessor (`out` sized as `points`).
    void sample(std::span<const Point3> points, std::span<MaterialId> out) const;
    /// The stack of cell (i, j): its materials and tops, bottom to top.
    void stackAt(std::uint32_t i, std::uint32_t j, std::vector<MaterialId>& material,
                 std::vector<float>& top) const;
    /// The stacks of the cells [i0, i0 + ni) x [j0, j0 + nj) as a StackGrid on the matching
    /// sub-grid (flags and voxel source kept). Throws ValueError for a box outside the grid.
    StackGrid extract(std::uint32_t i0, std::uint32_t j0, std::uint32_t ni,
                      std::uint32_t nj) const;
    /// The whole model as a StackGrid (equal to the source of a lossless build).
    StackGrid toStackGrid() const;

    /// Bytes of every part.
    QuadStackMemory memoryUsage() const;
    /// Check every invariant (node rectangles and children, entry and heightfield references,
    /// material ids, heightfield sizes against their owners): ValueError naming the node or
    /// entry and the problem.
    void validate() const;

    friend bool operator==(const QuadStack&, const QuadStack&) = default;

  private:
    friend class Accessor;
    /// A node on the way down to a cell, with its rectangle.
    struct PathStep {
        std::uint32_t node;
        CellRect rect;
    };
    CellRect rootRect() const { return {0, 0, m_grid.nx, m_grid.ny}; }
    void pathTo(std::uint32_t i, std::uint32_t j, std::vector<PathStep>& path) const;
    void collectStack(std::span<const PathStep> path, std::uint32_t i, std::uint32_t j,
                      std::vector<MaterialId>& material, std::vector<float>& top) const;
    void deriveOrigins();

    Grid2D m_grid;
    double m_zBase = 0.0;
    MaterialTable m_materials;
    std::vector<Node> m_nodes;
    std::vector<MaterialId> m_entryMaterial;
    std::vector<std::uint32_t> m_entryHeightfield;
    std::vector<std::uint32_t> m_heightfieldOwner;
    std::vector<std::array<std::uint32_t, 2>> m_heightfieldOrigin; // of each owner's rectangle
    HeightfieldPool m_heightfields{0.0, 8};
    std::vector<std::uint8_t> m_cellFlags;
    std::optional<VoxelSource> m_voxelSource;
};

/// Coherent access to a QuadStack (as OpenVDB's ValueAccessor): caches the path to the last
/// leaf visited, so that a query in the same leaf skips the descent, and the decoded stack of
/// the last cell, so that queries down one column are a binary search. One per thread.
class Accessor {
  public:
    /// An accessor of `qs` (which must outlive it).
    explicit Accessor(const QuadStack& qs) : m_qs(&qs) {}
    /// f_m at a world point, as QuadStack::sample.
    MaterialId sample(const Point3& p);
    /// f_m at cell (i, j) and height above z_base, metres.
    MaterialId sampleCell(std::uint32_t i, std::uint32_t j, double heightAboveBaseM);

  private:
    void load(std::uint32_t i, std::uint32_t j);
    const QuadStack* m_qs;
    std::uint64_t m_cell = UINT64_MAX;
    std::vector<QuadStack::PathStep> m_path; // from the root to the last leaf
    std::vector<MaterialId> m_material;
    std::vector<float> m_top;
};

/// Build the QuadStack of a grid (thesis 5.2.3: top-down subdivision by equal attribute
/// sequence, then bottom-up propagation of the intervals common to all children, matched by
/// matchGstacks). Materials only: property columns are left out (the caller warns). Throws
/// ValueError for a material id of kStar or invalid options.
QuadStack buildQuadStack(const StackGrid& grid, const BuildOptions& options = {},
                         BuildStats* stats = nullptr);

/// Move every top of a grid to the nearest multiple of `quantumM` metres (error <= q/2 per
/// top; a top whose nearest multiple is not within q/2 as a float keeps its value) and
/// canonicalise; reports the intervals dropped and the largest error.
StackGrid quantizeHeights(const StackGrid& grid, double quantumM, BuildStats* stats = nullptr);

} // namespace strata::quadstack
