#pragma once
// Private to io/gml: the pieces of an SBRT-GML document shared by both encodings, and the two
// partition writers. See schema/README.md for the element layout.

#include "io/gml/GmlCrs.hpp"
#include "io/gml/XmlOut.hpp"
#include "strata/io/gml/StackGml.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace strata::io::gml {

/// A block of cells: columns i0 .. i0 + ni - 1, rows j0 .. j0 + nj - 1.
struct CellBlock {
    std::uint32_t i0 = 0, j0 = 0; ///< first column and row
    std::uint32_t ni = 1, nj = 1; ///< columns and rows
};

/// Everything the element writers need.
struct WriteContext {
    const StackGrid& grid;           ///< the model
    const GmlWriteOptions& options;  ///< writer options
    XmlOut& out;                     ///< the document
    CrsAxes crs;                     ///< CRS, axis labels and order
    std::vector<std::string> fields; ///< swe:field name of each property (NCName, unique)
    std::uint64_t done = 0;          ///< intervals written, for progress
    /// Report progress after `intervals` more intervals.
    void advance(std::uint64_t intervals);
};

/// gml:description, cis:CoverageFunction and the cis:Envelope of the whole model.
void writeCoverageHeader(WriteContext& ctx);
/// cis:CoverageFunction: intervals fastest, then x, then y, from `start` (CRS axis order).
void writeCoverageFunction(WriteContext& ctx, const CellBlock& start);
/// cis:Envelope of a block of cells from z_base up to z_base + topM.
void writeEnvelope(WriteContext& ctx, const CellBlock& block, double topM);
/// cis:RegularAxis elements of the horizontal axes of a block, in CRS order, with cell centres
/// as grid points; the vertical axis element is written by `vertical` at its CRS position.
template <class Vertical>
void writeHorizontalAxes(WriteContext& ctx, const CellBlock& block, Vertical vertical);
/// cis:GridLimits (Index3D) of a block whose stacks have at most `levels` intervals.
void writeGridLimits(WriteContext& ctx, const CellBlock& block, std::uint64_t levels);
/// cis:RangeType with the swe:DataRecord of material and properties.
void writeRangeType(WriteContext& ctx);
/// cis:RangeType referring to the record of the root ("#range").
void writeRangeTypeReference(WriteContext& ctx);
/// sbrt:StackModel: grid, base, materials, properties, flags, voxel source.
void writeStackModel(WriteContext& ctx);
/// cis:DomainSet + cis:RangeSet of a model without any interval: the 2D grid, all unknown.
void writeEmptyDomain(WriteContext& ctx);
/// The cis:PartitionSet of the standard encoding: one partition per non-empty stack.
void writeStandardPartitions(WriteContext& ctx);
/// The cis:PartitionSet of the compact encoding: one partition per non-empty tile.
void writeCompactPartitions(WriteContext& ctx);

/// Writes one cis:RegularAxis along model x (column) or y (row) for a block.
void writeRegularAxis(WriteContext& ctx, int crsAxis, const CellBlock& block);

template <class Vertical>
void writeHorizontalAxes(WriteContext& ctx, const CellBlock& block, Vertical vertical) {
    for (int a = 0; a < 3; ++a) {
        if (ctx.crs.roles[a] == AxisRole::Height)
            vertical(a);
        else
            writeRegularAxis(ctx, a, block);
    }
}

} // namespace strata::io::gml
