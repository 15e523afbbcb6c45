#pragma once
/// @file LayerModel.hpp
/// @brief Layer models (REGIS II / nlmod / MODFLOW style NetCDF: a top surface and per-unit
/// bottoms or thicknesses on a regular grid) read straight into stacks.
///
/// A layer model is already stack-shaped (thesis 3.3): in every cell, unit k spans
/// (bot[k], top_k] with top_0 = top(y, x) and top_k = bot[k-1]. Units become intervals top
/// down; zero-thickness units vanish; inactive cells (idomain <= 0) and NaN become unknown.

#include "strata/core/StackGrid.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

/// What a NaN bottom or thickness means.
enum class LayerNanMeaning {
    Unknown, ///< the unit's extent is not known: unknown material down to the next known bottom
    Absent,  ///< the unit is absent there (zero thickness), as in raw REGIS grids
};

/// Options of the layer-model reader. Variable names left empty are looked up among the
/// defaults given.
struct LayerModelReadOptions {
    /// Top surface (y, x), metres above datum; default "top".
    std::string topVariable;
    /// Unit bottoms (layer, y, x), metres above datum; default "bot", "botm", "bottom".
    std::string bottomVariable;
    /// Unit thicknesses (layer, y, x), metres, used when there are no bottoms; default
    /// "thickness", "thick".
    std::string thicknessVariable;
    /// Activity (layer, y, x): <= 0 is inactive (unknown); default "idomain" if present.
    std::string idomainVariable;
    /// Unit codes along the layer dimension (string or char variable); default "layer";
    /// without one, units are coded "1", "2", ... from the top.
    std::string layerVariable;
    /// Per-layer variables (layer, y, x) copied into per-interval property columns
    /// (e.g. "kh", "kv"); unknown intervals get NaN.
    std::vector<std::string> properties;
    /// SRS of x, y. Empty: the grid_mapping variable's EPSG code if any, else none (nlmod
    /// files are RD New, EPSG:28992, but do not say so).
    std::string srs;
    LayerNanMeaning nan = LayerNanMeaning::Unknown; ///< meaning of NaN bottoms / thicknesses
    /// Unit legend CSVs naming the layer codes (see readUnitLegendCsv); the first table that
    /// has a code wins; codes no table names are named by the code itself.
    std::vector<std::filesystem::path> legendCsvs;
};

/// True if `path` is a NetCDF file that looks like a layer model: a 2-D `top` variable and a
/// 3-D `bot`/`botm`/`bottom` or `thickness` variable. Never throws (false if unreadable).
bool isLayerModelNetcdf(const std::filesystem::path& path);

/// Read a layer model into a canonical StackGrid. The grid comes from the x / y
/// cell-centre coordinate variables (either may descend; one-cell axes take their size from
/// the delr / delc attributes); z_base is the deepest finite bottom; materials are the units
/// that occur in some stack, top down, coded by their layer names. Throws IoError /
/// ParseError / ValueError naming the file, the variable and, for crossing surfaces, the
/// cell and the unit.
StackGrid readLayerModel(const std::filesystem::path& path,
                         const LayerModelReadOptions& options = {});

} // namespace strata::io
