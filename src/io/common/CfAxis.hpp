#pragma once
// Private to io: CF coordinate axes, the one rule for every NetCDF reader (voxel models and
// layer models): which spatial axis a coordinate variable is, and the regular geometry its
// values describe.

#include "io/common/NetcdfFile.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace strata::io::detail {

/// The spatial axis a coordinate variable stands for.
enum class CfAxisRole { X, Y, Z };

/// The role of a coordinate variable from its axis attribute, standard name or name;
/// nothing if none of them tells. ParseError for an axis attribute other than X, Y or Z.
std::optional<CfAxisRole> cfAxisRole(const NetcdfFile& file, int var, const std::string& name);

/// The values of a numeric 1-D coordinate variable; ParseError if it is not numeric or too
/// large for the file (see checkDecodedSize).
std::vector<double> readCfCoordinates(const NetcdfFile& file, int var, const std::string& name,
                                      std::size_t count, bool compressed);

/// A regular axis: cells of `spacing` from `origin` (SRS units or metres, world z for z).
struct CfAxisFit {
    double origin = 0.0;     ///< lower edge of the first cell along the axis
    double spacing = 1.0;    ///< cell size, > 0
    bool descending = false; ///< the file stores the values in decreasing order
};

/// How to read the values of an axis.
struct CfAxisRules {
    bool centres = true;     ///< values are cell centres (else lower cell edges)
    bool compressed = false; ///< the file is NetCDF-4 (for the size limits of a bounds read)
    /// A global attribute giving the cell size of a one-cell axis when the variable has no
    /// bounds or resolution (MODFLOW delr along x, delc along y); nullptr for none.
    const char* globalCellSize = nullptr;
};

/// Fit the values of coordinate variable `var` (named `name`): finite, strictly monotonic
/// and regular (every value within max(1e-6 cell, 4 rounding units of the storage type,
/// 1e-12 relative) of the straight line through the first and last value); positive = "down" values
/// are depths and are negated. A one-cell axis takes its size from its bounds variable, else its
/// `resolution` attribute (number or text such as "100 m"), else `rules.globalCellSize`. ParseError
/// "<file>: coordinate variable '<name>'
/// ..." otherwise.
CfAxisFit fitCfAxis(const NetcdfFile& file, int var, const std::string& name,
                    std::vector<double> values, const CfAxisRules& rules);

} // namespace strata::io::detail
