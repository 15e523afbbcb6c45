// Legend CSV: `code,name[,r,g,b]` rows naming and colouring the labels of a voxel model.

#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"

#include <string>
#include <vector>

namespace strata::io {

namespace {

std::uint8_t colourChannel(const std::string& text, const char* channel, const std::string& where) {
    auto v = detail::parseInteger(text);
    if (!v || *v < 0 || *v > 255)
        throw ParseError(where + ": " + channel + " = '" + text + "' is not an integer 0-255");
    return std::uint8_t(*v);
}

} // namespace

Legend readLegendCsv(const std::filesystem::path& path) {
    CsvReader reader(path); // ',' ';' or tab, as the first line says
    Legend legend;
    std::map<std::int64_t, std::size_t> lineOf;
    bool first = true;
    CsvRecord record;
    while (reader.next(record)) {
        const std::string where = reader.where(record.line);
        const auto& f = record.fields;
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
        lineOf.emplace(*code, record.line);
    }
    return legend;
}

} // namespace strata::io
