// AGS 4 (rules of the AGS 4.0/4.1 data format: quoted CSV rows led by a data descriptor) and
// AGS 3.1 (groups "**NAME", headings "*NAME", "<UNITS>" and "<CONT>" rows, 240-character
// lines) split into groups of rows.

#include "io/borehole/AgsGroups.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

namespace strata::io::detail {

std::optional<std::size_t> AgsGroup::column(std::string_view heading) const {
    const std::string h = asciiLower(heading);
    for (std::size_t c = 0; c < headings.size(); ++c)
        if (asciiLower(headings[c]) == h)
            return c;
    return std::nullopt;
}

std::vector<const AgsGroup*> AgsFile::find(std::string_view name) const {
    std::vector<const AgsGroup*> found;
    const std::string n = asciiLower(name);
    for (const auto& g : groups)
        if (asciiLower(g.name) == n)
            found.push_back(&g);
    return found;
}

namespace {

/// Fit a row's fields to the headings: missing trailing fields are empty (lenient), extra
/// fields must be empty.
std::vector<std::string> alignFields(std::vector<std::string> f, const AgsGroup& g,
                                     const std::string& where) {
    if (f.size() > g.headings.size()) {
        for (std::size_t c = g.headings.size(); c < f.size(); ++c)
            if (!f[c].empty())
                throw ParseError(where + ": row has " + std::to_string(f.size()) +
                                 " fields but group " + g.name + " has " +
                                 std::to_string(g.headings.size()) + " headings (line " +
                                 std::to_string(g.headingLine) + ")");
        f.resize(g.headings.size());
    }
    f.resize(g.headings.size());
    return f;
}

AgsGroup& currentGroup(AgsFile& file, const std::string& where, const std::string& what) {
    if (file.groups.empty())
        throw ParseError(where + ": " + what + " before the first group");
    return file.groups.back();
}

void requireHeadings(const AgsGroup& g, const std::string& where, const char* what) {
    if (g.headingLine == 0)
        throw ParseError(where + ": " + what + " row in group " + g.name +
                         " before its HEADING row");
}

/// AGS files are comma-separated whatever their first row looks like.
CsvReaderOptions agsCsv() {
    CsvReaderOptions o;
    o.delimiter = ',';
    return o;
}

} // namespace

AgsFile parseAgs4(const std::filesystem::path& path) {
    AgsFile file{path, {}};
    CsvReader reader(path, agsCsv());
    CsvRecord record;
    while (reader.next(record)) {
        const std::string where = reader.where(record.line);
        auto f = std::move(record.fields);
        const std::string kind = f.front();
        f.erase(f.begin());
        if (kind == "GROUP") {
            if (f.empty() || f.front().empty())
                throw ParseError(where + ": GROUP row without a group name");
            file.groups.push_back({f.front(), record.line, 0, 0, {}, {}, {}});
            continue;
        }
        AgsGroup& g = currentGroup(file, where, "\"" + kind + "\" row");
        if (kind == "HEADING") {
            if (g.headingLine != 0)
                throw ParseError(where + ": second HEADING row in group " + g.name +
                                 " (the first is on line " + std::to_string(g.headingLine) + ")");
            while (!f.empty() && f.back().empty())
                f.pop_back();
            g.headings = std::move(f);
            g.headingLine = record.line;
            g.units.assign(g.headings.size(), "");
        } else if (kind == "UNIT") {
            requireHeadings(g, where, "UNIT");
            g.units = alignFields(std::move(f), g, where);
            g.unitLine = record.line;
        } else if (kind == "TYPE") {
            requireHeadings(g, where, "TYPE");
        } else if (kind == "DATA") {
            requireHeadings(g, where, "DATA");
            g.rows.push_back({record.line, alignFields(std::move(f), g, where)});
        } else {
            throw ParseError(where + ": unknown AGS 4 data descriptor '" + kind +
                             "'; expected GROUP, HEADING, UNIT, TYPE or DATA");
        }
    }
    return file;
}

namespace {

std::string stripMarks(std::string h) {
    while (!h.empty() && (h.front() == '*' || h.front() == '?'))
        h.erase(0, 1);
    return h;
}

/// Append a <CONT> row to the row it continues, field by field.
void continueRow(std::vector<std::string>& row, std::vector<std::string> f, const AgsGroup& g,
                 const std::string& where) {
    f[0].clear();
    f = alignFields(std::move(f), g, where);
    for (std::size_t c = 1; c < row.size(); ++c)
        row[c] += f[c];
}

} // namespace

AgsFile parseAgs3(const std::filesystem::path& path) {
    AgsFile file{path, {}};
    CsvReader reader(path, agsCsv());
    CsvRecord record;
    // What the previous non-blank line was, so heading lines can run on and <CONT> rows know
    // what they continue.
    enum class Last { None, Heading, Units, Data } last = Last::None;
    while (reader.next(record)) {
        const std::string where = reader.where(record.line);
        auto f = std::move(record.fields);
        const std::string& first = f.front();
        if (first.starts_with("**")) {
            std::string name = stripMarks(first);
            if (name.empty())
                throw ParseError(where + ": group line without a group name");
            file.groups.push_back({name, record.line, 0, 0, {}, {}, {}});
            last = Last::None;
            continue;
        }
        AgsGroup& g = currentGroup(file, where, "line");
        if (first.starts_with("*")) {
            if (g.headingLine != 0 && last != Last::Heading)
                throw ParseError(where + ": headings of group " + g.name +
                                 " after its data (headings start on line " +
                                 std::to_string(g.headingLine) + ")");
            // A heading line longer than 240 characters ends with a comma and runs on.
            while (!f.empty() && f.back().empty())
                f.pop_back();
            for (auto& h : f)
                g.headings.push_back(stripMarks(h));
            if (g.headingLine == 0)
                g.headingLine = record.line;
            g.units.assign(g.headings.size(), "");
            last = Last::Heading;
        } else if (first == "<UNITS>") {
            requireHeadings(g, where, "<UNITS>");
            f[0].clear();
            g.units = alignFields(std::move(f), g, where);
            g.unitLine = record.line;
            last = Last::Units;
        } else if (first == "<CONT>") {
            if (last == Last::Data)
                continueRow(g.rows.back().fields, std::move(f), g, where);
            else if (last == Last::Units)
                continueRow(g.units, std::move(f), g, where);
            else
                throw ParseError(where + ": <CONT> row in group " + g.name +
                                 " does not follow a data or <UNITS> row");
        } else {
            requireHeadings(g, where, "data");
            g.rows.push_back({record.line, alignFields(std::move(f), g, where)});
            last = Last::Data;
        }
    }
    return file;
}

} // namespace strata::io::detail
