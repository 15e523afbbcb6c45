#include "io/common/XmlIn.hpp"

#include "io/common/Libxml.hpp"
#include "strata/util/Error.hpp"

#include <libxml/xmlreader.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace strata::io::xml {

namespace {
const char* cc(const xmlChar* s) { return s ? reinterpret_cast<const char*>(s) : ""; }
const xmlChar* xc(const char* s) { return reinterpret_cast<const xmlChar*>(s); }

/// Parser options: never the network, line numbers past 65535, CDATA as text. Deliberately
/// absent: XML_PARSE_NOENT (entity substitution), XML_PARSE_DTDLOAD/DTDATTR/DTDVALID (DTD
/// loading), XML_PARSE_HUGE (unbounded text nodes), XML_PARSE_XINCLUDE.
constexpr int kParseOptions = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOCDATA;

/// Keep the first libxml2 error for the message.
struct FirstError {
    bool set = false;
    long line = 0, column = 0;
    std::string message;
};

void onError(void* data, xmlErrorPtr error) {
    auto* first = static_cast<FirstError*>(data);
    if (first->set || !error || error->level < XML_ERR_ERROR)
        return;
    first->set = true;
    first->line = error->line;
    first->column = error->int2;
    first->message = error->message ? error->message : "malformed XML";
    while (!first->message.empty() && (first->message.back() == '\n'))
        first->message.pop_back();
}
} // namespace

std::uint64_t XmlSource::size() const {
    if (memory)
        return memory->size();
    std::error_code ec;
    auto n = std::filesystem::file_size(path, ec);
    return ec ? 0 : n;
}

struct XmlIn::Impl {
    xmlTextReaderPtr reader = nullptr;
    FirstError error;
    std::string text;
    NoExternalLoads noLoads;
};

XmlIn::XmlIn(XmlSource source) : m_impl(std::make_unique<Impl>()), m_source(std::move(source)) {
    initLibxml();
    const std::string name = m_source.path.string();
    if (m_source.memory) {
        m_impl->reader = xmlReaderForMemory(m_source.memory->data(), int(m_source.memory->size()),
                                            name.c_str(), nullptr, kParseOptions);
    } else {
        std::ifstream probe(m_source.path);
        if (!probe)
            throw IoError(name +
                          ": cannot open the file: " + std::generic_category().message(errno));
        m_impl->reader = xmlReaderForFile(name.c_str(), nullptr, kParseOptions);
    }
    if (!m_impl->reader)
        throw IoError(name + ": cannot open the file for XML reading");
    xmlTextReaderSetStructuredErrorHandler(m_impl->reader, onError, &m_impl->error);
}

XmlIn::~XmlIn() {
    if (m_impl->reader)
        xmlFreeTextReader(m_impl->reader);
}

bool XmlIn::next() {
    if (m_popPending) {
        m_path.pop_back();
        m_popPending = false;
    }
    for (;;) {
        const int rc = xmlTextReaderRead(m_impl->reader);
        if (rc < 0 || m_impl->error.set)
            failLibxml();
        if (rc == 0)
            return false;
        switch (xmlTextReaderNodeType(m_impl->reader)) {
        case XML_READER_TYPE_ELEMENT:
            m_kind = XmlNode::Start;
            m_path.emplace_back(cc(xmlTextReaderConstName(m_impl->reader)));
            m_popPending = isEmpty();
            return true;
        case XML_READER_TYPE_END_ELEMENT:
            m_kind = XmlNode::End;
            m_popPending = true;
            return true;
        case XML_READER_TYPE_TEXT:
        case XML_READER_TYPE_CDATA:
            m_kind = XmlNode::Text;
            return true;
        case XML_READER_TYPE_DOCUMENT_TYPE: {
            // The parser has read ahead of the DOCTYPE (by up to a buffer): search the whole
            // prolog for its line.
            XmlLocation at = here();
            at.qname = "!DOCTYPE";
            at.lookBack = at.line;
            failAt(at, "a DOCTYPE is not allowed in " + m_source.format +
                           " (DTDs and entities are never processed)");
        }
        case XML_READER_TYPE_ENTITY_REFERENCE:
            fail("entity references are not allowed in " + m_source.format);
        default:
            break; // comments, processing instructions, white space
        }
    }
}

std::string_view XmlIn::ns() const { return cc(xmlTextReaderConstNamespaceUri(m_impl->reader)); }
std::string_view XmlIn::local() const { return cc(xmlTextReaderConstLocalName(m_impl->reader)); }

bool XmlIn::is(const char* nsUri, const char* localName) const {
    return m_kind == XmlNode::Start && local() == localName && ns() == nsUri;
}

bool XmlIn::isEmpty() const { return xmlTextReaderIsEmptyElement(m_impl->reader) == 1; }

std::optional<std::string> XmlIn::attr(const char* name, const char* nsUri) const {
    xmlChar* v = nsUri ? xmlTextReaderGetAttributeNs(m_impl->reader, xc(name), xc(nsUri))
                       : xmlTextReaderGetAttribute(m_impl->reader, xc(name));
    if (!v)
        return std::nullopt;
    std::string s = cc(v);
    xmlFree(v);
    return s;
}

std::string XmlIn::requireAttr(const char* name, const char* nsUri) const {
    auto v = attr(name, nsUri);
    if (!v)
        fail(std::string("attribute '") + name + "' is missing");
    return *v;
}

const std::string& XmlIn::readText() {
    std::string& text = m_impl->text;
    text.clear();
    if (isEmpty())
        return text;
    while (next()) {
        if (m_kind == XmlNode::Text)
            text += cc(xmlTextReaderConstValue(m_impl->reader));
        else if (m_kind == XmlNode::Start)
            fail("an element is not allowed here; expected text");
        else if (m_kind == XmlNode::End)
            return text;
    }
    fail("the document ends inside this element");
}

void XmlIn::skip() {
    if (m_kind != XmlNode::Start || isEmpty())
        return;
    int depth = 1;
    while (depth > 0 && next()) {
        if (m_kind == XmlNode::Start && !isEmpty())
            ++depth;
        if (m_kind == XmlNode::End)
            --depth;
    }
}

XmlLocation XmlIn::here(long textOffset) const {
    XmlLocation where;
    xmlNodePtr node = xmlTextReaderCurrentNode(m_impl->reader);
    long line = node ? xmlGetLineNo(node) : -1;
    // Element nodes keep lines below 65535 exactly; past that the parser's line (a little
    // ahead, by at most its read-ahead) is the best libxml2 offers.
    if (line <= 0 || line >= 65535)
        line = xmlTextReaderGetParserLineNumber(m_impl->reader);
    where.line = line;
    where.qname = m_path.empty() ? std::string() : m_path.back();
    where.textOffset = textOffset;
    return where;
}

std::string XmlIn::elementPath() const {
    std::string p;
    for (const auto& e : m_path)
        p += (p.empty() ? "" : "/") + e;
    return p;
}

void XmlIn::fail(const std::string& what, long textOffset) const {
    const auto at = resolveLocation(m_source, here(textOffset));
    const std::string path = elementPath();
    throw ParseError(at.str() + ": " + what +
                     (path.empty() ? std::string() : " (in " + path + ")"));
}

void XmlIn::failAt(const XmlLocation& where, const std::string& what) const {
    throw ParseError(resolveLocation(m_source, where).str() + ": " + what);
}

void XmlIn::failLibxml() const {
    const FirstError& e = m_impl->error;
    const long line = e.set ? e.line : xmlTextReaderGetParserLineNumber(m_impl->reader);
    const long column = e.set ? e.column : xmlTextReaderGetParserColumnNumber(m_impl->reader);
    const SourceLocation at{m_source.path.string(), std::uint32_t(std::max(0L, line)),
                            std::uint32_t(std::max(0L, column))};
    throw ParseError(at.str() + ": malformed XML: " + (e.set ? e.message : std::string("the parser stopped")));
}

double XmlIn::fractionRead() const {
    const auto size = m_source.size();
    const long consumed = xmlTextReaderByteConsumed(m_impl->reader);
    return size && consumed > 0 ? std::min(1.0, double(consumed) / double(size)) : 0.0;
}

} // namespace strata::io::xml
