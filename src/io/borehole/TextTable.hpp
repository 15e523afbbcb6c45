#pragma once
// Private to io/borehole: text lines with their numbers, delimited fields with quotes, and
// locale-independent numbers, shared by the CSV, AGS and legend readers.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::io::detail {

/// One physical line of a text file (CR and a leading UTF-8 BOM removed).
struct TextLine {
    std::size_t number = 0; ///< 1-based line number
    std::string text;       ///< the line without its end-of-line characters
};

/// All lines of a text file; throws IoError naming the file if it cannot be read. The whole
/// file is held in memory, which its size bounds.
std::vector<TextLine> readTextLines(const std::filesystem::path& path);

/// Split a line at `delimiter`; double quotes protect delimiters and "" is a literal quote;
/// unquoted fields are trimmed. Throws ParseError "<where>: unterminated quoted field".
std::vector<std::string> splitFields(std::string_view line, char delimiter,
                                     const std::string& where);

/// The delimiter a header line most likely uses: ',', ';' or '\t' (',' on a tie).
char detectDelimiter(std::string_view header);

/// A finite number in C-locale notation (leading '+' allowed, blanks trimmed); with
/// `decimalComma` a lone ',' is read as the decimal point. Nothing for anything else.
std::optional<double> parseNumber(std::string_view text, bool decimalComma = false);

/// Copy without leading and trailing blanks (space, tab).
std::string trim(std::string_view text);
/// Header name in a comparable form: trimmed, lower case, blanks and '-' as '_'.
std::string normalName(std::string_view text);
/// "<file>:<line>" for messages.
std::string where(const std::filesystem::path& file, std::size_t line);
/// A number for messages (%.10g).
std::string fmt(double value);

} // namespace strata::io::detail
