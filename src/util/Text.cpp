#include "strata/util/Text.hpp"

#include <algorithm>
#include <charconv>

namespace strata {

std::string asciiLower(std::string_view text) {
    std::string s(text);
    for (auto& c : s)
        if (c >= 'A' && c <= 'Z')
            c = char(c - 'A' + 'a');
    return s;
}

std::string trimBlanks(std::string_view text) {
    auto b = text.find_first_not_of(" \t");
    if (b == std::string_view::npos)
        return {};
    return std::string(text.substr(b, text.find_last_not_of(" \t") - b + 1));
}

namespace {
// The shortest form picks "1e+05" over "100000" (one character less); people read map
// coordinates and depths in fixed notation, so fixed is used whenever it is not long.
template <class T> std::string shortestOf(T value) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, value);
    std::string s(buf, r.ptr);
    const T mag = value < 0 ? -value : value;
    if (s.find('e') != std::string::npos && mag >= T(1e-4) && mag < T(1e15)) {
        r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
        s.assign(buf, r.ptr);
    }
    return s;
}
} // namespace

std::string shortestDecimal(double value) { return shortestOf(value); }

std::string shortestDecimal(float value) { return shortestOf(value); }

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates) {
    const auto lower = asciiLower(word);
    const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
    std::optional<std::string> best;
    std::size_t bestDistance = allowed + 1;
    for (const auto& c : candidates) {
        auto d = editDistance(lower, asciiLower(c));
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

} // namespace strata
