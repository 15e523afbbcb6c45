// Legend CSV: `code,name[,r,g,b]` rows naming and colouring the labels of a voxel model.

#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/CsvLine.hpp"
#include "strata/util/Error.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace strata::io {

namespace {

std::string trimmed(const std::string& s) { return trimBlanks(s); }

/// Split one line into fields; double quotes protect commas, "" is a literal quote.
std::vector<std::string> splitCsv(const std::string& line, const std::string& where) {
    return splitCsvLine(line, ',', where);
}

std::uint8_t colourChannel(const std::string& text, const char* channel, const std::string& where) {
    auto v = detail::parseInteger(text);
    if (!v || *v < 0 || *v > 255)
        throw ParseError(where + ": " + channel + " = '" + text + "' is not an integer 0-255");
    return std::uint8_t(*v);
}

} // namespace

Legend readLegendCsv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open the legend CSV");
    Legend legend;
    std::map<std::int64_t, std::size_t> lineOf;
    std::string line;
    bool first = true;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        if (number == 1 && line.starts_with("\xEF\xBB\xBF"))
            line.erase(0, 3);
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (trimmed(line).empty())
            continue;
        const std::string where = path.string() + ":" + std::to_string(number);
        auto f = splitCsv(line, where);
        bool header = first && !detail::parseInteger(f[0]);
        first = false;
        if (header)
            continue;
        if (f.size() != 2 && f.size() != 5)
            throw ParseError(where + ": expected code,name or code,name,r,g,b but found " +
                             std::to_string(f.size()) + " fields");
        auto code = detail::parseInteger(f[0]);
        if (!code)
            throw ParseError(where + ": code '" + f[0] + "' is not an integer label");
        if (f[1].empty())
            throw ParseError(where + ": the name of code " + f[0] + " is empty");
        if (auto it = lineOf.find(*code); it != lineOf.end())
            throw ParseError(where + ": code " + std::to_string(*code) +
                             " is already defined on line " + std::to_string(it->second));
        Material m;
        m.code = std::to_string(*code);
        m.name = f[1];
        if (f.size() == 5)
            m.colour = Rgb{colourChannel(f[2], "red", where), colourChannel(f[3], "green", where),
                           colourChannel(f[4], "blue", where)};
        legend.emplace(*code, std::move(m));
        lineOf.emplace(*code, number);
    }
    if (in.bad())
        throw IoError(path.string() + ": read error");
    return legend;
}

} // namespace strata::io
