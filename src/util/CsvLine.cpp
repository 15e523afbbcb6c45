#include "strata/util/CsvLine.hpp"

#include "strata/util/Error.hpp"

namespace strata {

std::string trimBlanks(std::string_view text) {
    auto b = text.find_first_not_of(" \t");
    if (b == std::string_view::npos) return {};
    return std::string(text.substr(b, text.find_last_not_of(" \t") - b + 1));
}

std::vector<std::string> splitCsvLine(std::string_view line, char delimiter,
                                      const std::string& where) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false, wasQuoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"' && trimBlanks(field).empty() && !wasQuoted) {
            quoted = wasQuoted = true;
            field.clear();
        } else if (c == delimiter) {
            fields.push_back(wasQuoted ? field : trimBlanks(field));
            field.clear();
            wasQuoted = false;
        } else if (!wasQuoted || (c != ' ' && c != '\t')) {
            field += c;
        }
    }
    if (quoted) throw ParseError(where + ": unterminated quoted field");
    fields.push_back(wasQuoted ? field : trimBlanks(field));
    return fields;
}

} // namespace strata
