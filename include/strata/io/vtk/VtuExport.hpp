#pragma once
/// @file VtuExport.hpp
/// @brief Export stacks as a VTK XML unstructured grid (.vtu) of hexahedra, for ParaView.

#include "strata/core/StackGrid.hpp"

#include <filesystem>

namespace strata::io {

/// What the exporter wrote.
struct VtuSummary {
    std::uint64_t points = 0; ///< number of points (4 per interval boundary used per stack)
    std::uint64_t cells = 0;  ///< number of hexahedra (one per interval of known material)
};

/// Write one hexahedron per interval of known material (unknown intervals hold no geology and
/// are left out), with cell data `material` (the material id, Int32) and one Float32 array
/// per per-interval property; world coordinates
/// as Float64 (x, y in SRS units, z metres above datum). Points are shared along a stack
/// (the top face of an interval is the bottom face of the next). Binary appended raw data,
/// little-endian, UInt64 headers; streamed, through a temporary file renamed at the end.
/// The material names travel as a FieldData string array `material_names`.
VtuSummary writeVtu(const StackGrid& grid, const std::filesystem::path& path);

} // namespace strata::io
