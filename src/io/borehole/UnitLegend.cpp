// Unit legend CSVs: code -> name[, colour], with the column names of common real tables
// (REGIS II "Tabellen bij naamgevingsreleases", GeoTOP REF_GTP_STR_UNIT, plain code,name).

#include "strata/io/borehole/UnitLegend.hpp"

#include "io/borehole/TextTable.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"

#include <array>
#include <optional>

namespace strata::io {

namespace {

using detail::normalName;

constexpr std::array kCodeNames = {"code",        "unit",      "unit_code", "legend_code",
                                   "str_unit_cd", "oude_code", "geol_leg",  "abbr_code"};
constexpr std::array kAliasNames = {"nieuwe_code"};
constexpr std::array kNameNames = {"name",         "unit_name",       "legend_name",
                                   "naam",         "naam_(regis_ii)", "description",
                                   "omschrijving", "abbr_desc"};
constexpr std::array<std::array<const char*, 3>, 3> kColourNames = {{
    {"r", "g", "b"},
    {"red", "green", "blue"},
    {"red_dec", "green_dec", "blue_dec"},
}};

template <std::size_t N>
std::optional<std::size_t> findColumn(const std::vector<std::string>& header,
                                      const std::array<const char*, N>& names) {
    for (const char* n : names)
        for (std::size_t c = 0; c < header.size(); ++c)
            if (normalName(header[c]) == n)
                return c;
    return std::nullopt;
}

/// Column positions of a legend table.
struct LegendLayout {
    std::size_t code = 0;
    std::size_t name = 1;
    std::optional<std::size_t> alias;
    std::optional<std::array<std::size_t, 3>> colour;
};

std::optional<LegendLayout> layoutFromHeader(const std::vector<std::string>& header) {
    auto code = findColumn(header, kCodeNames);
    auto name = findColumn(header, kNameNames);
    if (!code || !name)
        return std::nullopt;
    LegendLayout l{*code, *name, findColumn(header, kAliasNames), std::nullopt};
    for (const auto& rgb : kColourNames) {
        auto r = findColumn(header, std::array{rgb[0]});
        auto g = findColumn(header, std::array{rgb[1]});
        auto b = findColumn(header, std::array{rgb[2]});
        if (r && g && b) {
            l.colour = std::array{*r, *g, *b};
            break;
        }
    }
    return l;
}

std::uint8_t channel(const std::vector<std::string>& f, std::size_t column, const char* what,
                     const std::string& where) {
    auto v = detail::parseNumber(column < f.size() ? f[column] : std::string());
    if (!v || *v < 0 || *v > 255 || *v != double(int(*v)))
        throw ParseError(where + ": " + what + " = '" + (column < f.size() ? f[column] : "") +
                         "' is not an integer 0-255");
    return std::uint8_t(*v);
}

} // namespace

UnitLegend readUnitLegendCsv(const std::filesystem::path& path) {
    CsvReader reader(path);
    UnitLegend legend;
    struct Seen {
        std::size_t line = 0;
        bool alias = false;
    };
    std::map<std::string, Seen> lineOf;
    std::optional<LegendLayout> layout;
    CsvRecord record;
    while (reader.next(record)) {
        const std::string where = reader.where(record.line);
        const auto& f = record.fields;
        if (!layout) {
            layout = layoutFromHeader(f);
            if (layout)
                continue;
            layout = LegendLayout{};
            if (f.size() != 2 && f.size() != 5)
                throw ParseError(where + ": not a unit legend: expected a header naming a code "
                                         "and a name column, or rows code,name[,r,g,b]");
            layout->colour =
                f.size() == 5 ? std::optional(std::array<std::size_t, 3>{2, 3, 4}) : std::nullopt;
        }
        const std::string code = layout->code < f.size() ? f[layout->code] : "";
        if (code.empty())
            continue; // notes and footnotes of real tables
        Material m;
        m.code = code;
        m.name = layout->name < f.size() ? f[layout->name] : "";
        if (m.name.empty())
            throw ParseError(where + ": the name of unit '" + code + "' is empty");
        if (layout->colour) {
            const auto& c = *layout->colour;
            m.colour = Rgb{channel(f, c[0], "red", where), channel(f, c[1], "green", where),
                           channel(f, c[2], "blue", where)};
        }
        if (auto it = lineOf.find(code); it != lineOf.end() && !it->second.alias)
            throw ParseError(where + ": unit '" + code + "' is already defined on line " +
                             std::to_string(it->second.line));
        legend[code] = m;
        lineOf[code] = {record.line, false};
        // An alias (REGIS "Nieuwe code") never replaces another unit's own code.
        if (layout->alias && *layout->alias < f.size()) {
            const std::string& alias = f[*layout->alias];
            if (!alias.empty() && !lineOf.contains(alias)) {
                m.code = alias;
                legend[alias] = std::move(m);
                lineOf[alias] = {record.line, true};
            }
        }
    }
    return legend;
}

const Material* findUnit(const std::vector<UnitLegend>& legends, const std::string& code) {
    for (const auto& l : legends)
        if (auto it = l.find(code); it != l.end())
            return &it->second;
    return nullptr;
}

} // namespace strata::io
