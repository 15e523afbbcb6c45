#include "strata/util/CsvReader.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <iconv.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace strata {

namespace {

constexpr int kEof = std::char_traits<char>::eof();

bool blankOnly(std::string_view s) { return s.find_first_not_of(" \t") == std::string_view::npos; }

constexpr std::size_t kSniffBytes = 4096;

/// The UTF-16 encoding iconv should read `head` (the first bytes of a file) as: "UTF-16"
/// after a byte-order mark (iconv consumes it), "UTF-16LE" / "UTF-16BE" for text without one
/// whose every other byte is zero (ASCII headers: "i\0d\0" or "\0i\0d"); nothing for
/// anything else.
const char* utf16Encoding(std::string_view head) {
    if (head.size() >= 2 && ((head[0] == '\xFF' && head[1] == '\xFE') ||
                             (head[0] == '\xFE' && head[1] == '\xFF')))
        return "UTF-16";
    const std::size_t n = head.size() & ~std::size_t(1);
    if (n < 4) return nullptr;
    bool le = true, be = true;
    for (std::size_t k = 0; k < n; k += 2) {
        le = le && head[k] != '\0' && head[k + 1] == '\0';
        be = be && head[k] == '\0' && head[k + 1] != '\0';
    }
    return le ? "UTF-16LE" : be ? "UTF-16BE" : nullptr;
}

/// `bytes` of encoding `from` as UTF-8; ParseError naming the file and the byte offset of
/// the first byte that is not valid in `from`.
std::string toUtf8(const std::string& name, const std::string& bytes, const char* from) {
    iconv_t cd = iconv_open("UTF-8", from);
    if (cd == iconv_t(-1))
        throw IoError(name + ": cannot convert " + from + " text to UTF-8 (iconv)");
    std::string out(bytes.size() * 3 / 2 + 16, '\0');
    char* in = const_cast<char*>(bytes.data());
    std::size_t inLeft = bytes.size(), outDone = 0;
    while (inLeft > 0) {
        char* o = out.data() + outDone;
        std::size_t outLeft = out.size() - outDone;
        const std::size_t r = iconv(cd, &in, &inLeft, &o, &outLeft);
        outDone = out.size() - outLeft;
        if (r != std::size_t(-1)) break;
        if (errno == E2BIG) {
            out.resize(out.size() * 2);
            continue;
        }
        const auto offset = std::to_string(bytes.size() - inLeft);
        iconv_close(cd);
        throw ParseError(name + ": byte " + offset + " is not valid " + from +
                         (errno == EINVAL ? " (the file ends inside a character)" : " text"));
    }
    iconv_close(cd);
    out.resize(outDone);
    return out;
}

/// What binary data that is not delimited text looks like, for the message; nothing for text.
std::optional<std::string> binaryKind(std::string_view head) {
    if (head.starts_with("PK\x03\x04"))
        return "a ZIP archive (an Excel .xlsx or OpenDocument .ods workbook?)";
    if (head.starts_with("\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1"))
        return "an OLE2 compound file (an Excel 97-2003 .xls workbook?)";
    if (const auto nul = head.find('\0'); nul != std::string_view::npos)
        return "binary data (a NUL byte at byte " + std::to_string(nul) +
               "; UTF-16 text other than ASCII needs its byte-order mark)";
    return std::nullopt;
}

} // namespace

CsvReader::CsvReader(const std::filesystem::path& path, CsvReaderOptions options)
    : m_name(path.string()), m_options(options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(m_name + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw IoError(m_name + ": is a directory, expected a text file");
    auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*in)
        throw IoError(m_name + ": cannot open the file");
    std::string head(kSniffBytes, '\0');
    in->read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in->gcount()));
    if (utf16Encoding(head)) {
        // Read whole, as the conversion needs it; a table file, bounded by its size.
        head.append(std::istreambuf_iterator<char>(*in), std::istreambuf_iterator<char>());
        useText(std::move(head));
        return;
    }
    in->clear();
    in->seekg(0);
    m_in = std::move(in);
    m_buf = m_in->rdbuf();
    if (auto kind = binaryKind(head))
        throw ParseError(m_name + ": the file is " + *kind +
                         ", not delimited text; save the table as CSV (UTF-8)");
}

CsvReader::CsvReader(std::string name, std::string text, CsvReaderOptions options)
    : m_name(std::move(name)), m_options(options) {
    useText(std::move(text));
}

void CsvReader::useText(std::string text) {
    const std::string_view head(text.data(), std::min(text.size(), kSniffBytes));
    if (const char* from = utf16Encoding(head)) {
        text = toUtf8(m_name, text, from);
    } else if (auto kind = binaryKind(head)) {
        throw ParseError(m_name + ": the file is " + *kind +
                         ", not delimited text; save the table as CSV (UTF-8)");
    }
    m_in = std::make_unique<std::istringstream>(std::move(text));
    m_buf = m_in->rdbuf();
}

CsvReader::~CsvReader() = default;

int CsvReader::get() {
    int c = kEof;
    if (m_pendingPos < m_pending.size())
        c = static_cast<unsigned char>(m_pending[m_pendingPos++]);
    else
        c = m_buf->sbumpc();
    if (c == '\n')
        ++m_line, m_column = 1;
    else if (c != kEof)
        ++m_column;
    return c;
}

int CsvReader::peek() {
    if (m_pendingPos < m_pending.size())
        return static_cast<unsigned char>(m_pending[m_pendingPos]);
    return m_buf->sgetc();
}

void CsvReader::detectDelimiter() {
    // Read ahead to the end of the first non-blank line (quotes respected, bounded), keep
    // the bytes for the parser, and count separators on that line.
    std::size_t lineStart = m_pending.size();
    bool quoted = false;
    while (m_pending.size() < m_options.maxRecordBytes) {
        int c = m_buf->sbumpc();
        if (c == kEof)
            break;
        m_pending += char(c);
        if (c == '"')
            quoted = !quoted;
        if (c != '\n' || quoted)
            continue;
        std::string_view line(m_pending.data() + lineStart, m_pending.size() - lineStart);
        if (line.find_first_not_of(" \t\r\n") != std::string_view::npos)
            break;
        lineStart = m_pending.size();
    }
    m_delimiter = detectCsvDelimiter(std::string_view(m_pending).substr(lineStart));
}

bool CsvReader::next(CsvRecord& record) {
    if (!m_started) {
        m_started = true;
        for (int k = 0; k < 3; ++k) {
            int c = m_buf->sbumpc();
            if (c == kEof)
                break;
            m_pending += char(c);
        }
        if (m_pending == "\xEF\xBB\xBF")
            m_pending.clear(); // a byte-order mark is not part of the first field
        if (m_options.delimiter)
            m_delimiter = m_options.delimiter;
        else
            detectDelimiter();
    }
    while (readRecord(record)) {
        bool blank = true;
        for (std::size_t k = 0; k < record.fields.size() && blank; ++k)
            blank = record.fields[k].empty() && !record.quoted[k];
        if (!blank)
            return true;
    }
    return false;
}

bool CsvReader::readRecord(CsvRecord& r) {
    r.fields.clear();
    r.lines.clear();
    r.columns.clear();
    r.quoted.clear();
    if (peek() == kEof)
        return false;
    r.line = m_line;
    const char sep = m_delimiter;
    auto isBlank = [sep](int c) { return c == ' ' || (c == '\t' && sep != '\t'); };
    std::string field;
    bool inQuotes = false, wasQuoted = false, started = false;
    std::size_t fLine = m_line, fColumn = m_column, bytes = 0;
    auto push = [&] {
        r.fields.push_back(wasQuoted ? field : trimBlanks(field));
        r.lines.push_back(fLine);
        r.columns.push_back(fColumn);
        r.quoted.push_back(wasQuoted);
        field.clear();
        wasQuoted = started = false;
        fLine = m_line, fColumn = m_column;
    };
    const std::string limit = std::to_string(m_options.maxRecordBytes);
    for (;;) {
        const std::size_t line = m_line, column = m_column;
        const int c = get();
        if (c == kEof) {
            if (inQuotes)
                throw ParseError(where(fLine, fColumn) +
                                 ": the quoted field opened here is never closed (no closing "
                                 "double quote before the end of the file)");
            push();
            return true;
        }
        if (++bytes > m_options.maxRecordBytes) {
            if (inQuotes)
                throw ParseError(where(fLine, fColumn) +
                                 ": the quoted field opened here runs past " + limit +
                                 " bytes without a closing double quote; close the quote");
            throw ParseError(where(r.line, 1) + ": a record longer than " + limit + " bytes");
        }
        if (inQuotes) {
            if (c == '"') {
                if (peek() == '"')
                    get(), field += '"';
                else
                    inQuotes = false;
            } else if (c != '\r' || peek() != '\n') {
                field += char(c);
            }
            continue;
        }
        if (c == '\r')
            continue; // CRLF line ends and stray CRs
        if (c == '\n') {
            push();
            return true;
        }
        if (c == sep) {
            push();
            continue;
        }
        if (c == '"' && !wasQuoted && blankOnly(field)) {
            inQuotes = wasQuoted = started = true;
            field.clear();
            fLine = line, fColumn = column;
            continue;
        }
        if (isBlank(c)) {
            if (!wasQuoted)
                field += char(c); // trimmed at the end, kept inside
            continue;
        }
        if (!started)
            started = true, fLine = line, fColumn = column;
        field += char(c);
    }
}

SourceLocation CsvReader::location(std::size_t line, std::size_t column) const {
    return {m_name, std::uint32_t(line), std::uint32_t(column)};
}

SourceLocation CsvReader::location(const CsvRecord& record, std::size_t index) const {
    if (index >= record.fields.size())
        return location(record.line);
    return location(record.lines[index], record.columns[index]);
}

std::string CsvReader::where(std::size_t line) const { return location(line).str(); }

std::string CsvReader::where(std::size_t line, std::size_t column) const {
    return location(line, column).str();
}

std::string CsvReader::where(const CsvRecord& record, std::size_t index) const {
    return location(record, index).str();
}

char detectCsvDelimiter(std::string_view header) {
    std::size_t comma = 0, semicolon = 0, tab = 0;
    bool quoted = false;
    for (char c : header) {
        if (c == '\n' && !quoted)
            break;
        if (c == '"')
            quoted = !quoted;
        else if (!quoted && c == ',')
            ++comma;
        else if (!quoted && c == ';')
            ++semicolon;
        else if (!quoted && c == '\t')
            ++tab;
    }
    if (semicolon > comma && semicolon >= tab)
        return ';';
    if (tab > comma && tab > semicolon)
        return '\t';
    return ',';
}

std::optional<double> parseCsvNumber(std::string_view text, bool decimalComma) {
    std::string s = trimBlanks(text);
    if (!s.empty() && s.front() == '+')
        s.erase(0, 1);
    if (decimalComma && s.find(',') != std::string::npos && s.find('.') == std::string::npos &&
        s.find(',') == s.rfind(','))
        s[s.find(',')] = '.';
    if (s.empty())
        return std::nullopt;
    double v = 0.0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::string joinCsvNames(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

} // namespace strata
