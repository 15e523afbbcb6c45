#include "io/netcdf/StackNetcdfLayout.hpp"

#include <cctype>

namespace strata::io::stacknc {

namespace {
bool isAsciiAlnum(unsigned char c) { return c < 0x80 && std::isalnum(c); }
} // namespace

std::string cfFlagWord(std::string_view name, std::uint64_t id) {
    std::string word;
    word.reserve(name.size());
    for (std::size_t k = 0; k < name.size(); ++k) {
        auto c = static_cast<unsigned char>(name[k]);
        bool legal = isAsciiAlnum(c) || c == '_' || c == '-' || c == '.' || c == '+' || c == '@';
        if (legal) {
            word += char(c);
            continue;
        }
        word += '_';
        // Skip the continuation bytes so one non-ASCII character gives one '_'.
        while (c >= 0xC0 && k + 1 < name.size() &&
               (static_cast<unsigned char>(name[k + 1]) & 0xC0) == 0x80)
            ++k;
    }
    if (word.empty()) word = "material_" + std::to_string(id);
    return word;
}

std::string propertyVarName(std::string_view property) {
    std::string out = kPropertyPrefix;
    for (char ch : property) {
        auto c = static_cast<unsigned char>(ch);
        out += isAsciiAlnum(c) || c == '_' ? ch : '_';
    }
    return out;
}

long long epsgCode(std::string_view srs) {
    constexpr std::string_view prefix = "EPSG:";
    if (srs.size() <= prefix.size() || srs.substr(0, prefix.size()) != prefix) return -1;
    auto digits = srs.substr(prefix.size());
    // Real codes have at most 6 digits; the bound keeps the value inside an int attribute.
    if (digits.size() > 9) return -1;
    long long code = 0;
    for (char ch : digits) {
        if (ch < '0' || ch > '9') return -1;
        code = code * 10 + (ch - '0');
    }
    return code;
}

} // namespace strata::io::stacknc
