#include "PointsCsv.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

namespace strata::cli {

PointsCsvReader::PointsCsvReader(const std::filesystem::path& path, const ColumnMap& columns)
    : m_reader(path) {
    if (!m_reader.next(m_record))
        throw ParseError(path.string() + ":1: empty file; expected a header line x,y,z");
    const auto& names = m_record.fields;
    m_columns = names.size();
    const char* axis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        auto given = columns.find(axis[a]);
        const std::string want = given == columns.end() ? axis[a] : given->second;
        bool found = false;
        for (std::size_t k = 0; k < names.size() && !found; ++k)
            if (asciiLower(names[k]) == asciiLower(want))
                m_col[a] = k, found = true;
        if (!found)
            throw ParseError(m_reader.where(m_record.line) + ": the header has no column '" +
                             want + "' for " + axis[a] + "; name it with --columns " + axis[a] +
                             "=NAME; the file's columns are " + joinCsvNames(names));
    }
}

bool PointsCsvReader::next(std::vector<CsvPoint>& batch, std::size_t max) {
    batch.clear();
    while (batch.size() < max && m_reader.next(m_record)) {
        const auto& fields = m_record.fields;
        if (fields.size() != m_columns)
            throw ParseError(m_reader.where(m_record.line) + ": " +
                             std::to_string(fields.size()) + " fields, the header has " +
                             std::to_string(m_columns));
        CsvPoint pt;
        double* dst[3] = {&pt.p.x, &pt.p.y, &pt.p.z};
        const char* axis[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            std::string f = fields[m_col[a]];
            auto v = parseCsvNumber(f, m_reader.decimalComma());
            if (!v)
                throw ParseError(m_reader.where(m_record, m_col[a]) + ": column '" + axis[a] +
                                 "': '" + f + "' is not a finite number");
            *dst[a] = *v;
            if (m_reader.decimalComma())
                for (auto& c : f)
                    c = c == ',' ? '.' : c; // the output is comma-separated
            if (a)
                pt.xyzText += ',';
            pt.xyzText += f;
        }
        batch.push_back(std::move(pt));
    }
    return !batch.empty();
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace strata::cli
