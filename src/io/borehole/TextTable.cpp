#include "io/borehole/TextTable.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/SourceLocation.hpp"
#include "strata/util/Text.hpp"

#include <cstdio>

namespace strata::io::detail {

std::optional<double> parseNumber(std::string_view text, bool decimalComma) {
    return parseCsvNumber(text, decimalComma);
}

std::string trim(std::string_view text) { return trimBlanks(text); }

std::string normalName(std::string_view text) {
    std::string s = asciiLower(trim(text));
    for (auto& c : s)
        if (c == ' ' || c == '\t' || c == '-')
            c = '_';
    return s;
}

std::string where(const std::filesystem::path& file, std::size_t line) {
    return SourceLocation{file.string(), std::uint32_t(line)}.str();
}

std::string fmt(double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", value);
    return buf;
}

} // namespace strata::io::detail
