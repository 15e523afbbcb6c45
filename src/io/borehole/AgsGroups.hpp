#pragma once
// Private to io/borehole: the group / heading / unit / data structure of AGS 4 and AGS 3
// files, with the line of every row for messages. Rows are records of the shared CSV reader,
// so a quoted field may hold a line break; a row keeps its first line.

#include "io/borehole/TextTable.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::io::detail {

/// One data row of a group, its fields aligned with the group's headings.
struct AgsRow {
    std::size_t line = 0;            ///< line of the row (its first line if continued)
    std::vector<std::string> fields; ///< one field per heading
};

/// One group (table) of an AGS file.
struct AgsGroup {
    std::string name;                  ///< group name, e.g. "LOCA", "GEOL", "HOLE"
    std::size_t line = 0;              ///< line of the GROUP / **GROUP row
    std::size_t headingLine = 0;       ///< line of the HEADING row (0 = none yet)
    std::size_t unitLine = 0;          ///< line of the UNIT / <UNITS> row (0 = none)
    std::vector<std::string> headings; ///< headings without AGS 3 '*' / '?' marks
    std::vector<std::string> units;    ///< unit per heading (empty strings if no unit row)
    std::vector<AgsRow> rows;          ///< data rows in file order

    /// Index of a heading (exact, case-insensitive), if present.
    std::optional<std::size_t> column(std::string_view heading) const;
};

/// An AGS file split into groups.
struct AgsFile {
    std::filesystem::path path;   ///< the file, for messages
    std::vector<AgsGroup> groups; ///< in file order; a repeated group appears twice

    /// Every group with this name (case-insensitive), in file order.
    std::vector<const AgsGroup*> find(std::string_view name) const;
};

/// Read and split an AGS 4 file ("GROUP", "HEADING", "UNIT", "TYPE", "DATA" rows). Throws
/// IoError if it cannot be read, ParseError "<file>:<line>: ..." for rows outside a group,
/// data before headings, unknown row types and rows with more non-empty fields than headings.
AgsFile parseAgs4(const std::filesystem::path& path);

/// Read and split an AGS 3 file ("**GROUP", "*HEADING" rows that may run over several
/// rows, "<UNITS>" rows, data rows and "<CONT>" rows whose fields continue the row above).
AgsFile parseAgs3(const std::filesystem::path& path);

} // namespace strata::io::detail
