#pragma once
/// @file QuadStackNetcdf.hpp
/// @brief QuadStack files: NetCDF-4 with the grid, z_base and material table in the root group
/// as in a stack file, and groups for the tree, the gstack entries and the heightfield pool;
/// marked by the global attribute strata_format = "quadstack". Read back bit-exact.

#include "strata/quadstack/QuadStack.hpp"
#include "strata/util/Progress.hpp"

#include <filesystem>

namespace strata::io {

/// Options of the QuadStack writer.
struct QuadStackNetcdfWriteOptions {
    /// zlib level 0-9 (0 = none; shuffle is on when > 0): 9 by default, as the residual
    /// stream, most of the file, comes out ~8 % smaller than at 4 for little time.
    int deflateLevel = 9;
    ProgressFn progress;  ///< progress (stage "writing")
};

/// Write a QuadStack to `path` through a temporary file renamed at the end. Throws IoError or
/// ValueError (a QuadStack that does not validate, or whose nodes, entries or heightfields
/// are not numbered in the order buildQuadStack gives them, which the file leaves implicit).
void writeQuadStackNetcdf(const quadstack::QuadStack& qs, const std::filesystem::path& path,
                          const QuadStackNetcdfWriteOptions& options = {});

/// Read a QuadStack file. Throws IoError (unreadable), ParseError (layout wrong: names the
/// group, variable and what was expected) or ValueError (inconsistent tree, entries or
/// heightfields, sizes the file cannot justify); the message names the file.
quadstack::QuadStack readQuadStackNetcdf(const std::filesystem::path& path);

/// True if `path` is a NetCDF file with the global attribute strata_format = "quadstack".
bool isQuadStackNetcdf(const std::filesystem::path& path);

} // namespace strata::io
