#pragma once
// Private to io/borehole: names, numbers and places in messages shared by the CSV, AGS and
// legend readers (records themselves come from strata/util/CsvReader.hpp).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace strata::io::detail {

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
