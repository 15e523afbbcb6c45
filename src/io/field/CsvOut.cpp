#include "io/field/CsvOut.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>

namespace strata::io::detail {

namespace {
/// Records are collected and written in blocks of about this many bytes.
constexpr std::size_t kBlockBytes = 1 << 20;
} // namespace

CsvOut::CsvOut(const std::filesystem::path& path) : m_file(path) {
    m_out.open(m_file.tempPath(), std::ios::binary | std::ios::trunc);
    if (!m_out)
        throw IoError(path.string() + ": cannot open the file for writing");
}

void CsvOut::separate() {
    if (!m_first)
        m_buffer += ',';
    m_first = false;
}

void CsvOut::text(std::string_view value) {
    separate();
    const bool quote = value.find_first_of(",\"\r\n") != std::string_view::npos ||
                       (!value.empty() && (value.front() == ' ' || value.back() == ' ' ||
                                           value.front() == '\t' || value.back() == '\t'));
    if (!quote) {
        m_buffer += value;
        return;
    }
    m_buffer += '"';
    for (char c : value) {
        if (c == '"')
            m_buffer += '"';
        m_buffer += c;
    }
    m_buffer += '"';
}

void CsvOut::number(double value) {
    separate();
    if (!std::isnan(value))
        m_buffer += shortestDecimal(value);
}

void CsvOut::endRecord() {
    m_buffer += "\r\n";
    m_first = true;
    if (m_buffer.size() >= kBlockBytes) {
        m_out.write(m_buffer.data(), std::streamsize(m_buffer.size()));
        m_buffer.clear();
    }
}

void CsvOut::header(std::string_view names) {
    m_buffer += names;
    endRecord();
}

void CsvOut::commit() {
    m_out.write(m_buffer.data(), std::streamsize(m_buffer.size()));
    m_out.close();
    if (!m_out)
        throw IoError(m_file.target().string() + ": cannot write the file (disk full?)");
    m_file.commit();
}

} // namespace strata::io::detail
