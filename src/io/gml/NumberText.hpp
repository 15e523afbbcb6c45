#pragma once
// Private to io/gml: locale-independent number text. Writing is shortest round-trip
// (std::to_chars), so parsing the text with the same type gives the same bits; non-finite
// values use the XML Schema spellings NaN, INF and -INF.

#include <cstdint>
#include <string>
#include <string_view>

namespace strata::io::gml {

/// Append the shortest text that reads back as exactly `value`.
void appendNumber(std::string& out, double value);
/// Append the shortest text that reads back (as a float) as exactly `value`.
void appendNumber(std::string& out, float value);
/// Append an unsigned integer in decimal.
void appendNumber(std::string& out, std::uint64_t value);
/// The shortest round-trip text of a double.
std::string numberText(double value);
/// Decimal text of an unsigned integer.
std::string numberText(std::uint64_t value);

/// Parse a whole token as a double (XML Schema lexical forms incl. a leading '+', NaN, INF).
bool parseNumber(std::string_view token, double& value);
/// Parse a whole token as a float, rounding once from the decimal text.
bool parseNumber(std::string_view token, float& value);
/// Parse a whole token as a non-negative integer (a leading '+' is allowed).
bool parseNumber(std::string_view token, std::uint64_t& value);

/// Splits text at XML white space (space, tab, CR, LF), yielding tokens in order.
class TokenCursor {
  public:
    /// Tokens of `text` (which must outlive the cursor).
    explicit TokenCursor(std::string_view text) : m_text(text) {}
    /// The next token, or false at the end.
    bool next(std::string_view& token);
    /// Offset in the text just past the last token returned.
    std::size_t offset() const { return m_pos; }

  private:
    std::string_view m_text;
    std::size_t m_pos = 0;
};

/// True for the four XML white space characters.
inline bool isXmlSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

} // namespace strata::io::gml
