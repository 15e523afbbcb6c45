#pragma once
// Private to io/gml: namespaces, prefixes and the fixed identifiers of SBRT-GML, shared by the
// writer and the reader so both spell them one way (schema/README.md documents them).

#include <cstddef>
#include <cstdint>

namespace strata::io::gml {

/// Namespace of the Strata ADE, version 1.0 (schema/sbrt-1.0.xsd).
inline constexpr const char* kNsSbrt = "http://strata.example.org/sbrt/1.0";
/// Published location of the ADE schema (mapped onto schema/sbrt-1.0.xsd by schema/catalog.xml).
inline constexpr const char* kSbrtSchemaUrl = "http://strata.example.org/sbrt/1.0/sbrt.xsd";
/// OGC CIS 1.1 GML namespace and schema.
inline constexpr const char* kNsCis = "http://www.opengis.net/cis/1.1/gml";
inline constexpr const char* kCisSchemaUrl = "http://schemas.opengis.net/cis/1.1/gml/cisAll.xsd";
/// GML 3.2 namespace.
inline constexpr const char* kNsGml = "http://www.opengis.net/gml/3.2";
/// SWE Common 2.0 namespace.
inline constexpr const char* kNsSwe = "http://www.opengis.net/swe/2.0";
/// XLink namespace.
inline constexpr const char* kNsXlink = "http://www.w3.org/1999/xlink";
/// XML Schema instance namespace.
inline constexpr const char* kNsXsi = "http://www.w3.org/2001/XMLSchema-instance";

/// The CRS of the grid indices of a 3-D grid (cis:GridLimits).
inline constexpr const char* kIndex3dCrs = "http://www.opengis.net/def/crs/OGC/0/Index3D";

/// gml:id of the swe:DataRecord that tiles and stacks point at ("#range").
inline constexpr const char* kRangeId = "range";
/// gml:id of the material table, the code space of the material field ("#materials").
inline constexpr const char* kMaterialsId = "materials";
/// gml:id of the root coverage.
inline constexpr const char* kCoverageId = "sbrt";
/// gml:id of the sbrt:StackModel.
inline constexpr const char* kModelId = "model";
/// Name of the material field of the range type and of the first tuple field.
inline constexpr const char* kMaterialField = "material";
/// Name of the tuple field holding the top of an interval.
inline constexpr const char* kTopField = "top";
/// definition URI of the material field.
inline constexpr const char* kMaterialDefinition = "http://strata.example.org/sbrt/1.0#material";

/// Most intervals one s or c element of sbrt:Stacks holds, so every text node stays far
/// below libxml2's 10 MB limit (a tuple is at most about 16 bytes per value).
inline constexpr std::size_t kMaxIntervalsPerElement = 1u << 15;
/// Most "cell flags" pairs one sbrt:CellFlags element holds (same reason).
inline constexpr std::size_t kMaxFlagPairsPerElement = 1u << 16;
/// Largest tile side of the compact encoding, cells.
inline constexpr std::uint32_t kMaxTileSize = 4096;

/// Cells any file may declare; past this a grid needs at least one byte of file per cell
/// (a compact tile spends at least four on every cell), so a tiny forged file cannot make
/// the reader allocate offsets for 10^12 cells.
inline constexpr std::uint64_t kCellFloor = std::uint64_t(1) << 22;
/// Largest grid a file of `bytes` bytes may declare, cells.
inline std::uint64_t maxCellsFor(std::uint64_t bytes) {
    return bytes > kCellFloor ? bytes : kCellFloor;
}

/// Top of an interval above z_base from an absolute height, as writer and reader compute it:
/// the standard encoding stores absolute heights, and the writer picks a height for which
/// this gives back the exact float.
inline float relativeTop(double absoluteM, double zBaseM) {
    return static_cast<float>(absoluteM - zBaseM);
}

} // namespace strata::io::gml
