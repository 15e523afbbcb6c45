#pragma once
// Private to io/gml: a small streaming XML writer over libxml2's xmlTextWriter. Element names
// are written as given (with their prefix); namespaces are declared as xmlns attributes by the
// caller. Every libxml2 failure becomes an IoError naming the target file.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace strata::io::gml {

/// Writes one XML document to a file, element by element, without building a tree.
class XmlOut {
  public:
    /// Create `file`; `target` names the file in messages (the final name of an atomic write).
    XmlOut(const std::filesystem::path& file, const std::filesystem::path& target);
    ~XmlOut();
    XmlOut(const XmlOut&) = delete;
    XmlOut& operator=(const XmlOut&) = delete;

    /// Open an element, e.g. "cis:Partition".
    void start(const char* qname);
    /// Write an attribute of the element just opened (value escaped).
    void attr(const char* qname, std::string_view value);
    /// Write escaped text content.
    void text(std::string_view text);
    /// Write bytes as they are (the caller guarantees they are well-formed XML content).
    void raw(std::string_view bytes);
    /// Close the innermost open element.
    void end();
    /// start + text + end.
    void element(const char* qname, std::string_view text) {
        start(qname);
        this->text(text);
        end();
    }
    /// Turn indentation of the elements written next on or off.
    void indent(bool on);
    /// Close everything, flush and close the file (throws IoError if anything failed).
    void finish();

  private:
    void check(int rc, const char* what);
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace strata::io::gml
