#include "strata/util/CsvReader.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace strata {

namespace {

constexpr int kEof = std::char_traits<char>::eof();

bool blankOnly(std::string_view s) { return s.find_first_not_of(" \t") == std::string_view::npos; }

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
    m_in = std::move(in);
    m_buf = m_in->rdbuf();
}

CsvReader::CsvReader(std::string name, std::string text, CsvReaderOptions options)
    : m_name(std::move(name)), m_in(std::make_unique<std::istringstream>(std::move(text))),
      m_buf(m_in->rdbuf()), m_options(options) {}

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
