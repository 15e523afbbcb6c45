#include "io/gml/XmlOut.hpp"

#include "strata/util/Error.hpp"

#include <libxml/xmlwriter.h>

namespace strata::io::gml {

struct XmlOut::Impl {
    xmlTextWriterPtr writer = nullptr;
    std::string target;
    std::string scratch;
};

namespace {
const xmlChar* xc(const char* s) { return reinterpret_cast<const xmlChar*>(s); }
} // namespace

XmlOut::XmlOut(const std::filesystem::path& file, const std::filesystem::path& target)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->target = target.string();
    m_impl->writer = xmlNewTextWriterFilename(file.c_str(), 0);
    if (!m_impl->writer)
        throw IoError(m_impl->target + ": cannot create the GML file");
    check(xmlTextWriterSetIndentString(m_impl->writer, xc("  ")), "set the indentation");
    check(xmlTextWriterSetIndent(m_impl->writer, 1), "set the indentation");
    check(xmlTextWriterStartDocument(m_impl->writer, "1.0", "UTF-8", nullptr),
          "write the XML declaration");
}

XmlOut::~XmlOut() {
    if (m_impl->writer)
        xmlFreeTextWriter(m_impl->writer);
}

void XmlOut::check(int rc, const char* what) {
    if (rc < 0)
        throw IoError(m_impl->target + ": cannot " + what + " (write failed; disk full?)");
}

void XmlOut::start(const char* qname) {
    check(xmlTextWriterStartElement(m_impl->writer, xc(qname)), "write an element");
}

void XmlOut::attr(const char* qname, std::string_view value) {
    m_impl->scratch.assign(value);
    check(xmlTextWriterWriteAttribute(m_impl->writer, xc(qname), xc(m_impl->scratch.c_str())),
          "write an attribute");
}

void XmlOut::text(std::string_view text) {
    m_impl->scratch.assign(text);
    check(xmlTextWriterWriteString(m_impl->writer, xc(m_impl->scratch.c_str())), "write text");
}

void XmlOut::raw(std::string_view bytes) {
    if (bytes.empty())
        return;
    check(xmlTextWriterWriteRawLen(m_impl->writer, reinterpret_cast<const xmlChar*>(bytes.data()),
                                   static_cast<int>(bytes.size())),
          "write text");
}

void XmlOut::end() { check(xmlTextWriterEndElement(m_impl->writer), "close an element"); }

void XmlOut::indent(bool on) {
    check(xmlTextWriterSetIndent(m_impl->writer, on ? 1 : 0), "set the indentation");
}

void XmlOut::finish() {
    check(xmlTextWriterEndDocument(m_impl->writer), "finish the document");
    // Freeing flushes and closes the file; a failed flush shows in the flush result first.
    check(xmlTextWriterFlush(m_impl->writer), "flush the file");
    xmlFreeTextWriter(m_impl->writer);
    m_impl->writer = nullptr;
}

} // namespace strata::io::gml
