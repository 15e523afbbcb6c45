// ESRI ASCII grids (Arc/Info ASCII, .asc): a key-value header, then nrows lines of ncols
// values from north to south. Parsed here, not by GDAL, so errors carry file:line.

#include "io/raster/RasterDetail.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>

namespace strata::io {

namespace {

/// Walks the text token by token, counting lines.
class Tokens {
  public:
    explicit Tokens(const std::string& text) : m_text(text) {}

    /// The next blank-separated token, or "" at the end; `line()` is its line.
    std::string_view next() {
        while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) {
            if (m_text[m_pos] == '\n')
                ++m_line;
            ++m_pos;
        }
        const std::size_t begin = m_pos;
        while (m_pos < m_text.size() && !std::isspace(static_cast<unsigned char>(m_text[m_pos])))
            ++m_pos;
        if (m_pos > begin)
            m_tokenLine = m_line;
        return std::string_view(m_text).substr(begin, m_pos - begin);
    }
    std::size_t line() const { return m_line; }
    /// Line of the last token returned (for "the file ends" messages).
    std::size_t tokenLine() const { return m_tokenLine; }
    std::size_t position() const { return m_pos; }
    void rewind(std::size_t pos, std::size_t line) { m_pos = pos, m_line = line; }

  private:
    const std::string& m_text;
    std::size_t m_pos = 0;
    std::size_t m_line = 1;
    std::size_t m_tokenLine = 1;
};

std::optional<double> number(std::string_view s) {
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    double v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size())
        return std::nullopt;
    return v;
}

/// Header keys and their values with the line each came from.
struct Header {
    std::map<std::string, std::pair<double, std::size_t>> values;
    std::size_t lastLine = 1;
};

Header readHeader(Tokens& t, const std::string& file) {
    static const char* const keys[] = {"ncols",     "nrows",       "xllcorner", "xllcenter",
                                       "yllcorner", "yllcenter",   "cellsize",  "dx",
                                       "dy",        "nodata_value"};
    Header h;
    for (;;) {
        const std::size_t pos = t.position(), line = t.line();
        std::string key = asciiLower(std::string(t.next()));
        if (std::find(std::begin(keys), std::end(keys), key) == std::end(keys)) {
            t.rewind(pos, line); // the first value of the grid
            return h;
        }
        const std::string where = file + ":" + std::to_string(t.tokenLine());
        auto text = t.next();
        auto v = number(text);
        if (!v || !std::isfinite(*v))
            throw ParseError(where + ": " + key + " = '" + std::string(text) + "' is not a number");
        if (h.values.contains(key))
            throw ParseError(where + ": " + key + " is given twice");
        h.values[key] = {*v, t.tokenLine()};
        h.lastLine = t.tokenLine();
    }
}

double require(const Header& h, std::initializer_list<const char*> keys, const std::string& file,
               const char* what) {
    for (const char* k : keys)
        if (auto it = h.values.find(k); it != h.values.end())
            return it->second.first;
    throw ParseError(file + ":" + std::to_string(h.lastLine) + ": the header has no " + what);
}

std::uint32_t count(const Header& h, const char* key, const std::string& file) {
    const double v = require(h, {key}, file, key);
    if (!(v >= 1 && v <= UINT32_MAX && v == std::floor(v)))
        throw ParseError(file + ":" + std::to_string(h.values.at(key).second) + ": " + key + " = " +
                         shortestDecimal(v) + " is not a positive integer");
    return std::uint32_t(v);
}

Grid2D gridOf(const Header& h, const std::string& file) {
    Grid2D g;
    g.nx = count(h, "ncols", file);
    g.ny = count(h, "nrows", file);
    const bool hasCellsize = h.values.contains("cellsize");
    g.dx = hasCellsize ? h.values.at("cellsize").first : require(h, {"dx"}, file, "cellsize");
    g.dy = hasCellsize ? g.dx : require(h, {"dy"}, file, "cellsize (or dy)");
    if (!(g.dx > 0) || !(g.dy > 0))
        throw ParseError(file + ":" + std::to_string(h.lastLine) + ": cell size " +
                         shortestDecimal(g.dx) + " x " + shortestDecimal(g.dy) +
                         " is not positive");
    const bool xCentre = h.values.contains("xllcenter"), yCentre = h.values.contains("yllcenter");
    g.x0 = require(h, {"xllcorner", "xllcenter"}, file, "xllcorner or xllcenter") -
           (xCentre ? g.dx / 2 : 0.0);
    g.y0 = require(h, {"yllcorner", "yllcenter"}, file, "yllcorner or yllcenter") -
           (yCentre ? g.dy / 2 : 0.0);
    return g;
}

} // namespace

RasterGrid readAsciiGrid(const std::filesystem::path& path, const RasterReadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(path.string() + ": no such file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const std::string file = path.string();
    Tokens t(text);
    const Header h = readHeader(t, file);
    RasterGrid r;
    r.grid = gridOf(h, file);
    // Every value takes at least two bytes ("0 "), so the file size bounds the grid.
    const std::uint64_t cells = std::uint64_t(r.grid.nx) * r.grid.ny;
    const std::uint64_t room = (text.size() - t.position()) / 2 + 1;
    if (cells > room)
        throw ParseError(file + ":" + std::to_string(h.values.at("nrows").second) + ": ncols x " +
                         "nrows = " + std::to_string(cells) + " values, but the rest of the " +
                         "file can hold at most " + std::to_string(room));
    if (auto it = h.values.find("nodata_value"); it != h.values.end())
        r.nodata = it->second.first;
    if (options.nodata)
        r.nodata = options.nodata;
    r.values.resize(cells);
    const std::size_t nx = r.grid.nx, ny = r.grid.ny;
    for (std::size_t row = 0; row < ny; ++row) {
        const std::size_t j = ny - 1 - row; // the file's first row is the north row
        for (std::size_t i = 0; i < nx; ++i) {
            auto token = t.next();
            const std::string where = file + ":" + std::to_string(t.tokenLine());
            if (token.empty())
                throw ParseError(where + ": the file ends after " + std::to_string(row * nx + i) +
                                 " of " + std::to_string(cells) + " values (ncols x nrows)");
            auto v = number(token);
            if (!v)
                throw ParseError(where + ": value '" + std::string(token) + "' is not a number");
            const bool isNodata = std::isnan(*v) || (r.nodata && *v == *r.nodata);
            r.values[i + nx * j] = isNodata ? std::nan("") : *v;
        }
    }
    if (auto extra = t.next(); !extra.empty())
        throw ParseError(file + ":" + std::to_string(t.tokenLine()) +
                         ": more than ncols x nrows = " + std::to_string(cells) + " values ('" +
                         std::string(extra) + "')");
    auto prj = path;
    prj.replace_extension(".prj");
    if (std::filesystem::exists(prj, ec)) {
        auto srs = detail::readPrjFile(prj);
        r.grid.srs = srs.id;
        r.srsWkt = srs.wkt;
    }
    if (!options.srs.empty())
        r.grid.srs = options.srs;
    return r;
}

} // namespace strata::io
