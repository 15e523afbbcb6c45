// Metadata of a voxel NetCDF file: SRS, nodata label and legend, and the inspection that puts
// the layout together.

#include "io/common/NetcdfText.hpp"
#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/util/Error.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

namespace strata::io::detail {

namespace {

std::string trim(std::string_view s) {
    auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos)
        return {};
    auto e = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(b, e - b + 1));
}

bool containsEpsg(const std::string& s) {
    for (std::size_t i = 0; i + 4 <= s.size(); ++i)
        if (std::toupper(static_cast<unsigned char>(s[i])) == 'E' &&
            std::toupper(static_cast<unsigned char>(s[i + 1])) == 'P' &&
            std::toupper(static_cast<unsigned char>(s[i + 2])) == 'S' &&
            std::toupper(static_cast<unsigned char>(s[i + 3])) == 'G')
            return true;
    return false;
}

/// "7415", "EPSG:7415", "urn:ogc:def:crs:EPSG::7415" -> "EPSG:7415"; anything else as is.
std::string normaliseEpsg(const std::string& text) {
    auto t = trim(text);
    if (parseInteger(t))
        return "EPSG:" + t;
    if (!containsEpsg(t))
        return t;
    auto e = t.find_last_not_of("0123456789");
    if (e == std::string::npos || e + 1 == t.size())
        return t;
    return "EPSG:" + t.substr(e + 1);
}

/// The EPSG code of the outermost CRS of a WKT string (WKT1 AUTHORITY and WKT2 ID both put
/// it last).
std::optional<std::string> epsgFromWkt(const std::string& wkt) {
    auto p = wkt.rfind("\"EPSG\"");
    if (p == std::string::npos)
        return std::nullopt;
    p += 6;
    while (p < wkt.size() && (wkt[p] == ' ' || wkt[p] == ',' || wkt[p] == '"'))
        ++p;
    auto e = p;
    while (e < wkt.size() && std::isdigit(static_cast<unsigned char>(wkt[e])))
        ++e;
    if (e == p)
        return std::nullopt;
    return "EPSG:" + wkt.substr(p, e - p);
}

/// An EPSG-like attribute given as text or as a number.
std::optional<std::string> epsgAttribute(const NetcdfFile& file, int var, const std::string& name) {
    if (auto t = file.textAttribute(var, name); t && !trim(*t).empty())
        return normaliseEpsg(*t);
    if (auto n = file.numberAttribute(var, name); n && n->size() == 1 && n->front() > 0)
        return "EPSG:" + std::to_string(std::llround(n->front()));
    return std::nullopt;
}

std::string srsFromCrsVariable(const NetcdfFile& file, int var) {
    // Strata's own identifier first: its crs_wkt names only the horizontal EPSG CRS (4326 for
    // OGC:CRS84, 28992 for 7415).
    if (auto id = file.textAttribute(var, "srs_id"); id && !trim(*id).empty())
        return trim(*id);
    for (const char* name : {"epsg_code", "epsg", "EPSG"})
        if (auto s = epsgAttribute(file, var, name))
            return *s;
    std::optional<std::string> wkt;
    for (const char* name : {"crs_wkt", "spatial_ref"})
        if (!wkt)
            wkt = file.textAttribute(var, name);
    if (wkt)
        if (auto s = epsgFromWkt(*wkt))
            return *s;
    if (wkt) {
        // Without an authority code, the CRS name (first quoted string) identifies it.
        auto b = wkt->find('"'), e = b == std::string::npos ? b : wkt->find('"', b + 1);
        if (e != std::string::npos && e > b + 1)
            return wkt->substr(b + 1, e - b - 1);
    }
    if (auto g = file.textAttribute(var, "grid_mapping_name"))
        return trim(*g);
    return {};
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;)
        out.push_back(w);
    return out;
}

/// An array-of-strings attribute (NetCDF-4 NC_STRING), if present.
std::optional<std::vector<std::string>> stringArray(const NetcdfFile& file, int var,
                                                    const char* name) {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(file.id(), var, name, &t, &len) != NC_NOERR || t != NC_STRING)
        return {};
    std::vector<char*> raw(len, nullptr);
    file.check(nc_get_att_string(file.id(), var, name, raw.data()),
               std::string("cannot read attribute ") + name);
    std::vector<std::string> out;
    for (char* s : raw)
        out.emplace_back(s ? s : "");
    nc_free_string(len, raw.data());
    return out;
}

/// The exact names our writer keeps, one per flag value: the char-array variable
/// material_name(material_table, material_name_strlen), or in older files the NC_STRING
/// attribute material_names of the label variable; none if neither fits.
std::optional<std::vector<std::string>> exactNames(const NetcdfFile& file, int var,
                                                   std::size_t count) {
    if (auto names = file.findVar(kVoxelNameVar)) {
        auto dims = file.varDims(*names);
        if (file.varType(*names) == NC_CHAR && dims.size() == 2 &&
            file.dimName(dims[0]) == kVoxelNameTableDim && file.dimLength(dims[0]) == count)
            return readStrings(file, *names, count);
    }
    return stringArray(file, var, "material_names");
}

std::optional<Rgb> parseHexColour(const std::string& s) {
    if (s.size() != 7 || s[0] != '#')
        return std::nullopt;
    unsigned v = 0;
    auto r = std::from_chars(s.data() + 1, s.data() + 7, v, 16);
    if (r.ec != std::errc() || r.ptr != s.data() + 7)
        return std::nullopt;
    return Rgb{std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v)};
}

Legend flagLegend(const NetcdfFile& file, const LabelVariable& v) {
    auto values = file.numberAttribute(v.id, "flag_values");
    auto meanings = file.textAttribute(v.id, "flag_meanings");
    if (!values || !meanings)
        return {};
    const std::string where = file.name().string() + ": variable '" + v.name + "': ";
    auto names = words(*meanings);
    if (names.size() != values->size())
        throw ParseError(where + "flag_meanings has " + std::to_string(names.size()) +
                         " words but flag_values has " + std::to_string(values->size()) +
                         " values");
    // Our writer keeps the exact names (flag_meanings cannot hold spaces or punctuation).
    auto exact = exactNames(file, v.id, names.size());
    if (exact && exact->size() != names.size())
        exact.reset();
    std::vector<std::string> colours;
    if (auto c = file.textAttribute(v.id, "flag_colors"))
        colours = words(*c);
    if (!colours.empty() && colours.size() != names.size())
        throw ParseError(where + "flag_colors has " + std::to_string(colours.size()) +
                         " entries but flag_values has " + std::to_string(values->size()));
    Legend legend;
    for (std::size_t k = 0; k < names.size(); ++k) {
        double code = (*values)[k];
        if (code != std::floor(code) || std::fabs(code) > 9.2e18)
            throw ParseError(where + "flag_values[" + std::to_string(k) +
                             "] = " + std::to_string(code) + " is not an integer label");
        Material m;
        m.code = std::to_string(std::int64_t(code));
        m.name = exact ? (*exact)[k] : names[k];
        if (!exact)
            for (auto& c : m.name)
                c = c == '_' ? ' ' : c;
        if (!colours.empty() && colours[k] != "none") {
            m.colour = parseHexColour(colours[k]);
            if (!m.colour)
                throw ParseError(where + "flag_colors entry '" + colours[k] +
                                 "' is not #rrggbb or none");
        }
        legend[std::int64_t(code)] = std::move(m);
    }
    return legend;
}

} // namespace

std::optional<std::int64_t> parseInteger(std::string_view text) {
    auto t = trim(text);
    if (!t.empty() && t[0] == '+')
        t.erase(0, 1);
    std::int64_t v = 0;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        return std::nullopt;
    return v;
}

std::string readSrs(const NetcdfFile& file, const LabelVariable& variable,
                    const std::array<FileAxis, 3>& dims) {
    if (auto gm = file.textAttribute(variable.id, "grid_mapping")) {
        // CF also allows "crs: x y"; the first word names the grid mapping variable.
        auto ws = words(*gm);
        std::string name = ws.empty() ? "" : ws.front();
        if (!name.empty() && name.back() == ':')
            name.pop_back();
        auto v = file.findVar(name);
        if (!v)
            throw ParseError(file.name().string() + ": variable '" + variable.name +
                             "': grid_mapping = \"" + *gm + "\" names no variable");
        return srsFromCrsVariable(file, *v);
    }
    for (const char* name : {"crs", "spatial_ref"})
        if (auto v = file.findVar(name))
            if (auto s = srsFromCrsVariable(file, *v); !s.empty())
                return s;
    // GeoTOP: epsg = "7415" on each coordinate variable.
    std::optional<std::string> horizontal, vertical;
    std::string horizontalName;
    for (const auto& a : dims) {
        auto s = epsgAttribute(file, a.coordVar, "epsg");
        if (!s)
            continue;
        if (a.role == Axis::Z) {
            vertical = s;
        } else if (horizontal && *horizontal != *s) {
            throw ParseError(file.name().string() + ": coordinate variables '" + horizontalName +
                             "' and '" + a.coordName + "' have different epsg attributes (" +
                             *horizontal + ", " + *s + ")");
        } else {
            horizontal = s, horizontalName = a.coordName;
        }
    }
    return horizontal ? *horizontal : vertical.value_or("");
}

std::optional<std::int64_t> readNodata(const NetcdfFile& file, const LabelVariable& variable) {
    auto [lo, hi] = voxelTypeRange(variable.type);
    for (const char* name : {"_FillValue", "missing_value"}) {
        auto n = file.numberAttribute(variable.id, name);
        if (!n || n->empty())
            continue;
        double v = n->front();
        if (v != std::floor(v) || v < double(lo) || v > double(hi))
            throw ParseError(file.name().string() + ": variable '" + variable.name + "': " + name +
                             " = " + std::to_string(v) + " is not a label of type " +
                             std::string(voxelTypeName(variable.type)));
        return std::int64_t(v);
    }
    return std::nullopt;
}

Legend readFileLegend(const NetcdfFile& file, const LabelVariable& variable,
                      const std::optional<std::filesystem::path>& legendCsv) {
    Legend legend = flagLegend(file, variable);
    if (!legendCsv)
        return legend;
    // The file's names win; the CSV adds colours and the labels the file does not describe.
    for (auto& [code, material] : readLegendCsv(*legendCsv)) {
        auto it = legend.find(code);
        if (it == legend.end())
            legend.emplace(code, std::move(material));
        else if (!it->second.colour)
            it->second.colour = material.colour;
    }
    return legend;
}

NetcdfFile openVoxelFile(const std::filesystem::path& path, ClassicHeader& header) {
    header = inspectClassicHeader(path);
    return NetcdfFile::openRead(path, header);
}

VoxelFileLayout inspectVoxelFile(const NetcdfFile& file, const ClassicHeader& header,
                                 const VoxelNetcdfReadOptions& options) {
    VoxelFileLayout layout;
    layout.variable = findLabelVariable(file, options.variable);
    layout.dims = readAxes(file, header, layout.variable, options.coords, layout.geometry);
    layout.geometry.grid.srs = readSrs(file, layout.variable, layout.dims);
    try {
        layout.geometry.validate();
    } catch (const ValueError& e) {
        throw ParseError(file.name().string() + ": " + e.what());
    }
    layout.nodata = readNodata(file, layout.variable);
    layout.legend = readFileLegend(file, layout.variable, options.legendCsv);
    return layout;
}

} // namespace strata::io::detail
