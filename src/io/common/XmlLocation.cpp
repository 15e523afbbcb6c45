// Column numbers for errors: libxml2 keeps only the line of an element, so the column of its
// start tag is found by reading that line again (only when an error is reported).

#include "io/common/XmlIn.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace strata::io::xml {

namespace {
/// Lines `first` .. `last` (1-based) of the source.
std::vector<std::string> sourceLines(const XmlSource& source, long first, long last) {
    std::vector<std::string> lines;
    std::istringstream fromMemory(source.memory ? std::string(*source.memory) : std::string());
    std::ifstream fromFile;
    if (!source.memory)
        fromFile.open(source.path);
    std::istream& in = source.memory ? static_cast<std::istream&>(fromMemory) : fromFile;
    std::string line;
    for (long n = 1; n <= last && std::getline(in, line); ++n)
        if (n >= first)
            lines.push_back(line);
    return lines;
}

bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':';
}

/// Column (0-based) of "<qname" as a whole name in `line`, or npos.
std::size_t findTag(const std::string& line, const std::string& qname) {
    const std::string needle = "<" + qname;
    for (auto pos = line.find(needle); pos != std::string::npos; pos = line.find(needle, pos + 1)) {
        const auto after = pos + needle.size();
        if (after >= line.size() || !isNameChar(line[after]))
            return pos;
    }
    return std::string::npos;
}
} // namespace

namespace {
std::pair<long, long> lineAndColumn(const XmlSource& source, const XmlLocation& where) {
    if (where.line <= 0 || where.qname.empty())
        return {where.line, 1};
    // A start tag written over several lines is recorded at its last line: look a few above.
    const long first = std::max(1L, where.line - std::max(0L, where.lookBack));
    const auto lines = sourceLines(source, first, where.line);
    for (long n = long(lines.size()) - 1; n >= 0; --n) {
        const std::string& text = lines[std::size_t(n)];
        const auto pos = findTag(text, where.qname);
        if (pos == std::string::npos)
            continue;
        long line = first + n, column = long(pos) + 1;
        if (where.textOffset < 0)
            return {line, column};
        // Move from the end of the start tag through the text, across its line breaks.
        const auto close = text.find('>', pos);
        if (close == std::string::npos)
            return {line, column};
        column = long(close) + 2;
        const auto rest = sourceLines(source, line, line + where.textOffset + 1);
        std::string joined;
        for (const auto& l : rest)
            joined += l + "\n";
        std::size_t at = close + 1;
        for (long k = 0; k < where.textOffset && at < joined.size(); ++k, ++at) {
            if (joined[at] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        return {line, column};
    }
    return {where.line, 1};
}
} // namespace

SourceLocation resolveLocation(const XmlSource& source, const XmlLocation& where) {
    const auto [line, column] = lineAndColumn(source, where);
    return {source.path.string(), std::uint32_t(std::max(0L, line)),
            std::uint32_t(std::max(0L, column))};
}

} // namespace strata::io::xml
