#pragma once
// Parsing the option texts of `strata render` (sizes, planes, points, NAME=VALUE pairs,
// colours) into render options. The parsers throw std::invalid_argument with a message for
// the user; RenderCommand.cpp turns each into a CLI11 validator, so a mistake is a usage error
// (exit 2) found before the model is read.

#include "strata/core/MaterialTable.hpp"
#include "strata/render/RenderOptions.hpp"


#include <string>
#include <utility>
#include <vector>

namespace strata::cli {

/// Comma-separated numbers of `text`, exactly `count` of them.
std::vector<double> parseNumberList(const std::string& text, std::size_t count);

/// "X1,Y1,X2,Y2" of two different map points.
std::vector<double> parseSectionLine(const std::string& text);

/// "WxH" -> width, height in pixels (1 .. 16384 each).
std::pair<std::uint32_t, std::uint32_t> parseImageSize(const std::string& text);

/// A view name of --view (oblique, top, north, south, east, west, below).
render::ViewPreset parseView(const std::string& text);

/// "NAME=VALUE" -> NAME, VALUE (VALUE a number in 0 .. 1).
std::pair<std::string, double> parseMaterialOpacity(const std::string& text);

/// "RRGGBB" or "#RRGGBB" -> colour.
Rgb parseColour(const std::string& text);

/// The id of a material named by name or source code, as strata calc names them; an unknown
/// name is a ValueError that lists the model's materials.
MaterialId materialByName(const MaterialTable& table, const std::string& ref,
                          const std::string& option);

} // namespace strata::cli
