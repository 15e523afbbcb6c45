#pragma once
/// @file SourceLocation.hpp
/// @brief A place in a text input, file:line:column, for messages of every text reader (XML,
/// CSV, AGS, map-algebra scripts).

#include <cstdint>
#include <string>

namespace strata {

/// A position in a text file; line and column count from 1, 0 means not known.
struct SourceLocation {
    std::string file;       ///< file name as the user gave it (or "<expr>" for inline text)
    std::uint32_t line = 0;   ///< 1-based line, 0 if unknown
    std::uint32_t column = 0; ///< 1-based column in bytes, 0 if unknown

    /// "file:line:column", "file:line" without a column, "file" without a line.
    std::string str() const {
        std::string s = file;
        if (line) {
            s += ":" + std::to_string(line);
            if (column) s += ":" + std::to_string(column);
        }
        return s;
    }
    friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

} // namespace strata
