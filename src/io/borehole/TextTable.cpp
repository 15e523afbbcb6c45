#include "io/borehole/TextTable.hpp"

#include "strata/util/CsvLine.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace strata::io::detail {

std::vector<TextLine> readTextLines(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw IoError(path.string() + ": is a directory, expected a text file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open the file");
    std::vector<TextLine> lines;
    std::string text;
    for (std::size_t number = 1; std::getline(in, text); ++number) {
        if (number == 1 && text.starts_with("\xEF\xBB\xBF"))
            text.erase(0, 3);
        // CRLF files (common for AGS) and stray CRs at the end of a line.
        while (!text.empty() && text.back() == '\r')
            text.pop_back();
        lines.push_back({number, std::move(text)});
        text.clear();
    }
    if (in.bad())
        throw IoError(path.string() + ": read error");
    return lines;
}

std::vector<std::string> splitFields(std::string_view line, char delimiter,
                                     const std::string& where) {
    return splitCsvLine(line, delimiter, where);
}

char detectDelimiter(std::string_view header) {
    std::size_t comma = 0, semicolon = 0, tab = 0;
    bool quoted = false;
    for (char c : header) {
        if (c == '"')
            quoted = !quoted;
        else if (!quoted && c == ',')
            ++comma;
        else if (!quoted && c == ';')
            ++semicolon;
        else if (!quoted && c == '\t')
            ++tab;
    }
    if (semicolon > comma && semicolon >= tab)
        return ';';
    if (tab > comma && tab > semicolon)
        return '\t';
    return ',';
}

std::optional<double> parseNumber(std::string_view text, bool decimalComma) {
    std::string s = trim(text);
    if (!s.empty() && s.front() == '+')
        s.erase(0, 1);
    if (decimalComma && s.find(',') != std::string::npos && s.find('.') == std::string::npos &&
        s.find(',') == s.rfind(','))
        s[s.find(',')] = '.';
    if (s.empty())
        return std::nullopt;
    double v = 0.0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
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
    return file.string() + ":" + std::to_string(line);
}

std::string fmt(double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", value);
    return buf;
}

} // namespace strata::io::detail
