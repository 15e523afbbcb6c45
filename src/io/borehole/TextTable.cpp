#include "io/borehole/TextTable.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/SourceLocation.hpp"
#include "strata/util/Text.hpp"

#include <cctype>
#include <cstdio>

namespace strata::io::detail {

std::optional<double> parseNumber(std::string_view text, bool decimalComma) {
    return parseCsvNumber(text, decimalComma);
}

std::string trim(std::string_view text) { return trimBlanks(text); }

namespace {

/// Where a trailing "(...)" or "[...]" starts in trimmed `t`, or npos.
std::size_t unitStart(std::string_view t) {
    if (t.size() < 2 || (t.back() != ')' && t.back() != ']')) return std::string_view::npos;
    const char open = t.back() == ')' ? '(' : '[';
    const auto at = t.rfind(open);
    return at == 0 ? std::string_view::npos : at; // a name that is all brackets stays
}

} // namespace

std::string normalName(std::string_view text) {
    std::string t = trim(text);
    if (const auto at = unitStart(t); at != std::string_view::npos) t = trim(t.substr(0, at));
    std::string s;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const char c = t[k];
        const bool sep = c == ' ' || c == '\t' || c == '-' || c == '_';
        const bool camel = k > 0 && std::isupper(static_cast<unsigned char>(c)) &&
                           std::islower(static_cast<unsigned char>(t[k - 1]));
        if ((sep || camel) && !s.empty() && s.back() != '_') s += '_';
        if (!sep) s += char(std::tolower(static_cast<unsigned char>(c)));
    }
    while (!s.empty() && s.back() == '_') s.pop_back();
    return s;
}

std::string headerUnit(std::string_view text) {
    const std::string t = trim(text);
    const auto at = unitStart(t);
    if (at == std::string_view::npos) return "";
    return asciiLower(trim(std::string_view(t).substr(at + 1, t.size() - at - 2)));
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
