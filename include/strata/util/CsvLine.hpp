#pragma once
/// @file CsvLine.hpp
/// @brief Splitting one line of delimited text (CSV, AGS) into fields.

#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// The text without leading and trailing blanks (spaces and tabs).
std::string trimBlanks(std::string_view text);

/// Split one line at `delimiter`. Double quotes protect delimiters and "" is a literal quote;
/// unquoted fields are trimmed, quoted ones kept as written (text after a closing quote is
/// kept, blanks after it are not). Throws ParseError "<where>: unterminated quoted field".
std::vector<std::string> splitCsvLine(std::string_view line, char delimiter,
                                      const std::string& where);

} // namespace strata
