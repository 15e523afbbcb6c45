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
/// Header name in a comparable form: a trailing unit in brackets dropped ("X (m)", "Z [m
/// NAP]"), words split at blanks, '-' and lower-to-upper case changes ("BoreholeID"), then
/// lower case joined by single '_' ("borehole_id").
std::string normalName(std::string_view text);
/// The unit a header gives in trailing brackets, lower case and trimmed ("m nap" for
/// "Z [m NAP]"); empty if none.
std::string headerUnit(std::string_view text);
/// "<file>:<line>" for messages.
std::string where(const std::filesystem::path& file, std::size_t line);
/// A number for messages (%.10g).
std::string fmt(double value);

} // namespace strata::io::detail
