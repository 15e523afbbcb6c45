#include "io/gml/NumberText.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace strata::io::gml {

namespace {
/// XML Schema spellings of non-finite values; true if one was appended.
template <class T> bool appendSpecial(std::string& out, T value) {
    if (std::isnan(value)) {
        out += "NaN";
        return true;
    }
    if (std::isinf(value)) {
        out += value > 0 ? "INF" : "-INF";
        return true;
    }
    return false;
}

template <class T> void appendShortest(std::string& out, T value) {
    if (appendSpecial(out, value))
        return;
    char buffer[32];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

/// Non-finite spellings accepted on input: XML Schema's and C's.
template <class T> bool parseSpecial(std::string_view t, T& value) {
    if (t == "NaN" || t == "nan") {
        value = std::numeric_limits<T>::quiet_NaN();
        return true;
    }
    if (t == "INF" || t == "+INF" || t == "inf") {
        value = std::numeric_limits<T>::infinity();
        return true;
    }
    if (t == "-INF" || t == "-inf") {
        value = -std::numeric_limits<T>::infinity();
        return true;
    }
    return false;
}

template <class T> bool parseFloating(std::string_view token, T& value) {
    if (token.empty())
        return false;
    if (parseSpecial(token, value))
        return true;
    // std::from_chars rejects a leading '+', which XML Schema allows.
    if (token.front() == '+') {
        token.remove_prefix(1);
        if (token.empty() || token.front() == '-' || token.front() == '+')
            return false;
    }
    auto end = token.data() + token.size();
    auto result = std::from_chars(token.data(), end, value, std::chars_format::general);
    // from_chars would also take "inf"/"nan" words; only digits reach here as finite values.
    return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}
} // namespace

void appendNumber(std::string& out, double value) { appendShortest(out, value); }
void appendNumber(std::string& out, float value) { appendShortest(out, value); }

void appendNumber(std::string& out, std::uint64_t value) {
    char buffer[24];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

std::string numberText(double value) {
    std::string s;
    appendNumber(s, value);
    return s;
}

std::string numberText(std::uint64_t value) {
    std::string s;
    appendNumber(s, value);
    return s;
}

bool parseNumber(std::string_view token, double& value) { return parseFloating(token, value); }
bool parseNumber(std::string_view token, float& value) { return parseFloating(token, value); }

bool parseNumber(std::string_view token, std::uint64_t& value) {
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    if (token.empty())
        return false;
    auto end = token.data() + token.size();
    auto result = std::from_chars(token.data(), end, value);
    return result.ec == std::errc() && result.ptr == end;
}

bool TokenCursor::next(std::string_view& token) {
    while (m_pos < m_text.size() && isXmlSpace(m_text[m_pos]))
        ++m_pos;
    if (m_pos >= m_text.size())
        return false;
    std::size_t start = m_pos;
    while (m_pos < m_text.size() && !isXmlSpace(m_text[m_pos]))
        ++m_pos;
    token = m_text.substr(start, m_pos - start);
    return true;
}

} // namespace strata::io::gml
