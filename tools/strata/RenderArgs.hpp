#pragma once
// Parsing the option texts of `strata render` (sizes, planes, points, NAME=VALUE pairs,
// colours) into render options; mistakes are CLI11 validation errors (usage, exit 2).

#include "strata/core/MaterialTable.hpp"
#include "strata/render/RenderOptions.hpp"

#include <string>
#include <utility>
#include <vector>

namespace strata::cli {

/// Comma-separated numbers of `text`, exactly `count` of them (throws CLI::ValidationError
/// naming `option`).
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& option);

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
