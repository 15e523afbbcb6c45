#include "PointsCsv.hpp"

#include "strata/util/CsvLine.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace strata::cli {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}
} // namespace

PointsCsvReader::PointsCsvReader(const std::filesystem::path& path) : m_path(path), m_in(path) {
    if (!m_in) throw IoError(path.string() + ": cannot open the points file");
    std::string header;
    if (!std::getline(m_in, header))
        throw ParseError(path.string() + ":1: empty file; expected a header line x,y,z");
    m_line = 1;
    if (header.size() >= 3 && header.compare(0, 3, "\xEF\xBB\xBF") == 0) header.erase(0, 3);
    auto names = splitCsvLine(header, ',', path.string() + ":1");
    m_columns = names.size();
    bool found[3] = {false, false, false};
    for (std::size_t k = 0; k < names.size(); ++k) {
        auto n = lower(trimBlanks(names[k]));
        if (n == "x") m_x = k, found[0] = true;
        if (n == "y") m_y = k, found[1] = true;
        if (n == "z") m_z = k, found[2] = true;
    }
    const char* axis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
        if (!found[a])
            throw ParseError(path.string() + ":1: the header has no column '" + axis[a] +
                             "'; expected a header naming the columns x,y,z");
}

bool PointsCsvReader::next(std::vector<CsvPoint>& batch, std::size_t max) {
    batch.clear();
    std::string line;
    while (batch.size() < max && std::getline(m_in, line)) {
        ++m_line;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trimBlanks(line).empty()) continue;
        auto where = m_path.string() + ":" + std::to_string(m_line) + ": ";
        auto fields = splitCsvLine(line, ',', where.substr(0, where.size() - 2));
        if (fields.size() != m_columns)
            throw ParseError(where + std::to_string(fields.size()) + " fields, the header has " +
                             std::to_string(m_columns));
        CsvPoint pt;
        double* dst[3] = {&pt.p.x, &pt.p.y, &pt.p.z};
        std::size_t col[3] = {m_x, m_y, m_z};
        const char* axis[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            auto f = trimBlanks(fields[col[a]]);
            auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), *dst[a]);
            if (ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(*dst[a]))
                throw ParseError(where + "column '" + axis[a] + "': '" + f +
                                 "' is not a finite number");
            if (a) pt.xyzText += ',';
            pt.xyzText += f;
        }
        batch.push_back(std::move(pt));
    }
    if (m_in.bad()) throw IoError(m_path.string() + ": read error");
    return !batch.empty();
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace strata::cli
