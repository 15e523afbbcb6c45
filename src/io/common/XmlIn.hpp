#pragma once
// Private to io: a pull cursor over libxml2's xmlTextReader for a file or a memory buffer, with
// the safety options every XML input of Strata gets (SBRT-GML, BRO XML): no network, no DTD, no
// entity expansion, no huge text nodes, so memory stays bounded by the input; errors
// "file:line:column: problem (in element path)".

#include "strata/util/SourceLocation.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::io::xml {

/// Where the bytes come from: a file, or memory (fuzzing) with a display name.
struct XmlSource {
    std::filesystem::path path;             ///< the file (or the name shown for memory input)
    std::optional<std::string_view> memory; ///< the bytes, if not read from `path`
    std::string format = "XML";             ///< format name for messages, e.g. "SBRT-GML"
    /// Size of the input in bytes (0 if the file cannot be sized).
    std::uint64_t size() const;
};

/// A position in the document: the line of an element's start tag and its qualified name,
/// plus an offset into its text for errors inside a value list.
struct XmlLocation {
    long line = 0;        ///< 1-based line (0: unknown)
    std::string qname;    ///< element name as written, used to find the column
    long textOffset = -1; ///< offset of the offending token in the element's text, or -1
    long lookBack = 4;    ///< lines above `line` where the start tag may begin
};

/// Node kinds the cursor reports.
enum class XmlNode { Start, End, Text, Other };

/// Pull parser over one document.
class XmlIn {
  public:
    /// Open the source (throws IoError if a file cannot be opened).
    explicit XmlIn(XmlSource source);
    ~XmlIn();
    XmlIn(const XmlIn&) = delete;
    XmlIn& operator=(const XmlIn&) = delete;

    /// Advance to the next start tag, end tag or text; false at the end of the document.
    /// Throws ParseError for malformed XML and for any DOCTYPE.
    bool next();
    /// Kind of the current node.
    XmlNode kind() const { return m_kind; }
    /// Namespace URI of the current element.
    std::string_view ns() const;
    /// Local name of the current element.
    std::string_view local() const;
    /// True if the current start tag is in `ns` with local name `local`.
    bool is(const char* ns, const char* local) const;
    /// True if the current start tag is empty (<a/>), so no End follows.
    bool isEmpty() const;
    /// An attribute of the current start tag (no namespace, or in `ns`).
    std::optional<std::string> attr(const char* name, const char* ns = nullptr) const;
    /// An attribute that must be present (throws ParseError naming it).
    std::string requireAttr(const char* name, const char* ns = nullptr) const;
    /// Text of the current start tag's content (text children concatenated), consuming the
    /// element up to its end tag; throws if it holds child elements.
    const std::string& readText();
    /// Skip the current element and everything in it (after this, the cursor is on its end).
    void skip();
    /// Location of the current element (for errors raised later).
    XmlLocation here(long textOffset = -1) const;
    /// Throw ParseError at the current element.
    [[noreturn]] void fail(const std::string& what, long textOffset = -1) const;
    /// Throw ParseError at a stored location.
    [[noreturn]] void failAt(const XmlLocation& where, const std::string& what) const;
    /// The source.
    const XmlSource& source() const { return m_source; }
    /// Fraction of the input consumed so far, 0-1.
    double fractionRead() const;

  private:
    std::string elementPath() const;
    [[noreturn]] void failLibxml() const;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    XmlSource m_source;
    XmlNode m_kind = XmlNode::Other;
    std::vector<std::string> m_path;
    bool m_popPending = false;
};

/// File, line and column of a location: the column of the start tag "<qname" on its line,
/// moved by the text offset if any (1 if the tag is not found there).
SourceLocation resolveLocation(const XmlSource& source, const XmlLocation& where);

} // namespace strata::io::xml
