#include "RenderArgs.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/util/Error.hpp"

#include <cmath>
#include <stdexcept>
#include <sstream>

namespace strata::cli {

namespace {
bool readNumber(const std::string& s, double& v) {
    std::size_t used = 0;
    try {
        v = std::stod(s, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == s.size() && std::isfinite(v);
}
} // namespace

std::vector<double> parseNumberList(const std::string& text, std::size_t count) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        double v = 0.0;
        if (!readNumber(item, v))
            throw std::invalid_argument("'" + item + "' in '" + text +
                                                   "' is not a finite number");
        out.push_back(v);
    }
    if (out.size() != count)
        throw std::invalid_argument("needs " + std::to_string(count) +
                                               " comma-separated numbers, got '" + text + "'");
    return out;
}

std::vector<double> parseSectionLine(const std::string& text) {
    auto v = parseNumberList(text, 4);
    if (v[0] == v[2] && v[1] == v[3])
        throw std::invalid_argument("the two points of a section line must differ, got '" + text + "'");
    return v;
}

std::pair<std::uint32_t, std::uint32_t> parseImageSize(const std::string& text) {
    const auto x = text.find_first_of("xX");
    double w = 0.0, h = 0.0;
    if (x == std::string::npos || !readNumber(text.substr(0, x), w) ||
        !readNumber(text.substr(x + 1), h) || w != std::floor(w) || h != std::floor(h) ||
        w < 1 || h < 1 || w > 16384 || h > 16384)
        throw std::invalid_argument("must be WIDTHxHEIGHT in pixels, each 1 .. 16384 "
                                             "(e.g. 1056x884), got '" + text + "'");
    return {std::uint32_t(w), std::uint32_t(h)};
}

render::ViewPreset parseView(const std::string& text) {
    using V = render::ViewPreset;
    static const std::pair<const char*, V> views[] = {
        {"oblique", V::Oblique}, {"top", V::Top},   {"north", V::North}, {"south", V::South},
        {"east", V::East},       {"west", V::West}, {"below", V::Below}};
    for (const auto& [name, v] : views)
        if (text == name) return v;
    throw std::invalid_argument("'" + text + "' is not a view; use oblique, top, "
                                         "north, south, east, west or below");
}

std::pair<std::string, double> parseMaterialOpacity(const std::string& text) {
    const auto eq = text.rfind('=');
    double v = 0.0;
    if (eq == std::string::npos || eq == 0 || !readNumber(text.substr(eq + 1), v) || v < 0.0 ||
        v > 1.0)
        throw std::invalid_argument("must be MATERIAL=OPACITY with OPACITY in 0 .. 1 "
                                                "(share of light stopped per metre), got '" +
                                                    text + "'");
    return {text.substr(0, eq), v};
}

Rgb parseColour(const std::string& text) {
    std::string hex = text.starts_with('#') ? text.substr(1) : text;
    if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
        throw std::invalid_argument("must be a colour RRGGBB (hexadecimal, e.g. "
                                                   "ffffff) or 'transparent', got '" + text + "'");
    const auto v = std::stoul(hex, nullptr, 16);
    return {std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v)};
}

MaterialId materialByName(const MaterialTable& table, const std::string& ref,
                          const std::string& option) {
    try {
        return algebra::resolveMaterial(table, ref);
    } catch (const ValueError& e) {
        std::string message = option + ": " + e.what();
        // A near miss is answered with a suggestion only; list the materials then too.
        if (message.find("the model has") == std::string::npos) {
            std::string list;
            for (std::size_t id = 1; id < table.size(); ++id) {
                const auto& m = table.at(MaterialId(id));
                list += (list.empty() ? "" : ", ") + m.name +
                        (m.code.empty() || m.code == m.name ? "" : " (" + m.code + ")");
            }
            message += "; the model's materials: " + list;
        }
        throw ValueError(message);
    }
}

} // namespace strata::cli
