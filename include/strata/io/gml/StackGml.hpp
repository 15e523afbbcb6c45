#pragma once
/// @file StackGml.hpp
/// @brief SBRT-GML: the SBR as an OGC CIS 1.1 coverage (GML 3.2.1) extended by the Strata ADE
/// schema (namespace http://strata.example.org/sbrt/1.0, schema/ and schema/README.md), in
/// two encodings: standard (CIS elements only, one partition per stack) and compact (tiles
/// of compact interval lists). Reading is streaming, refuses the network and never expands
/// entities; writing is streaming and atomic.

#include "strata/core/StackGrid.hpp"
#include "strata/util/Progress.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace strata::io {

/// The two SBRT-GML encodings (schema/README.md shows both).
enum class GmlEncoding : std::uint8_t {
    Standard, ///< only CIS 1.1 elements: one cis:Partition per non-empty stack, 1 x 1 x K grid
    Compact,  ///< sbrt:StackCoverage: one cis:Partition per tile, intervals as sbrt:Stacks lists
};

/// The name of an encoding as the CLI spells it: "standard" or "compact".
std::string_view gmlEncodingName(GmlEncoding encoding);
/// Parse "standard" or "compact" (throws ValueError naming the accepted words).
GmlEncoding parseGmlEncoding(std::string_view name);

/// Options of the SBRT-GML writer.
struct GmlWriteOptions {
    GmlEncoding encoding = GmlEncoding::Compact; ///< which encoding to write
    std::uint32_t tileSize = 64;                 ///< compact: cells per tile side, 1-4096
    bool keepAllMaterials = false; ///< write every material, not only those intervals use
    ProgressFn progress;           ///< progress (stage "writing GML")
};

/// Write a validated grid as SBRT-GML, streaming, through a temporary file renamed at the
/// end (a failure leaves any existing `path` untouched). Numbers are written shortest
/// round-trip, so reading gives the same bits. Materials keep their ids (unused ones are
/// left out unless keepAllMaterials; reading fills their ids with empty entries). Stacks
/// without intervals and tiles without intervals are not written. Throws ValueError (invalid
/// grid or options; standard encoding only: a top that no absolute double height can carry,
/// which needs |z_base| over about 5e8 times the top) or IoError.
void writeGml(const StackGrid& grid, const std::filesystem::path& path,
              const GmlWriteOptions& options = {});

/// Options of the SBRT-GML reader.
struct GmlReadOptions {
    /// Largest interval count stored with 32-bit offsets (a parameter for tests only).
    std::uint64_t narrowOffsetLimit = UINT32_MAX;
    ProgressFn progress; ///< progress (stage "reading GML"), by bytes of the file
};

/// Read an SBRT-GML file in either encoding, or a hand-written document in the style of
/// thesis figure 4.7 (root SBRT:StackBasedTerrain, once made well-formed XML). Streaming;
/// no network, no DTD, no entity expansion (a DOCTYPE is refused), text nodes bounded by
/// libxml2's 10 MB limit; sizes are checked against what the file can hold before anything
/// large is allocated. Checks what XSD cannot: value counts against grid sizes, axis labels
/// against axes and the SRS, tops finite and strictly increasing, material ids in the table,
/// partitions inside the grid and not overlapping (cells outside every partition hold empty
/// stacks), the interval total. Throws ParseError "file:line:column: problem (element path)"
/// for bad content, IoError if unreadable. The result is validated.
StackGrid readGml(const std::filesystem::path& path, const GmlReadOptions& options = {});

/// True if the file's root element is an SBRT-GML coverage (either encoding) or a
/// thesis-style SBRT document; reads only up to the root element, never throws.
bool isSbrtGml(const std::filesystem::path& path);

} // namespace strata::io
