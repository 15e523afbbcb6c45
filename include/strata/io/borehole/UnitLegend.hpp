#pragma once
/// @file UnitLegend.hpp
/// @brief Unit legends: tables mapping a unit code (AGS legend code, REGIS / GeoTOP unit code)
/// to its name and colour, read from CSV.

#include "strata/core/MaterialTable.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace strata::io {

/// Unit code -> Material{name, code, colour}.
using UnitLegend = std::map<std::string, Material>;

/// Read a unit legend CSV. The header names the columns (matched ignoring case):
/// code: code, unit, unit_code, legend_code, str_unit_cd, oude code (REGIS II table);
/// a second code column "nieuwe code" (REGIS II) adds an alias for the same unit;
/// name: name, unit_name, legend_name, naam, naam (regis ii), description, omschrijving;
/// colour (optional, 0-255): r/g/b, red/green/blue or red_dec/green_dec/blue_dec.
/// Without a recognised header the rows are `code,name[,r,g,b]`. Rows with an empty code
/// (notes, footnotes) are skipped; a code defined twice is a ParseError naming both lines.
/// Handles a UTF-8 BOM, CRLF, quoted fields and ; or tab separators.
UnitLegend readUnitLegendCsv(const std::filesystem::path& path);

/// Look a code up in several legends; the first that has it wins.
const Material* findUnit(const std::vector<UnitLegend>& legends, const std::string& code);

} // namespace strata::io
