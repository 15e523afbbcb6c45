#pragma once
/// @file StackNetcdf.hpp
/// @brief The SBR as a NetCDF-4 / CF-1.8 file: stacks as a contiguous ragged array (sample
/// dimension = intervals, instance dimension = cells), readable by ncdump, GDAL and xarray.

#include "strata/core/StackGrid.hpp"
#include "strata/util/Progress.hpp"

#include <cstdint>
#include <filesystem>

namespace strata::io {

/// Options of the stack NetCDF writer.
struct StackNetcdfWriteOptions {
    int deflateLevel = 4;  ///< zlib level 0-9 (0 = no compression); shuffle is on when > 0
    ProgressFn progress;   ///< progress (stage "writing")
};

/// Write a grid (any validated StackGrid) to `path`, through a temporary file renamed at the
/// end, so a failure never leaves a half-written file under that name. Throws IoError.
void writeStackNetcdf(const StackGrid& grid, const std::filesystem::path& path,
                      const StackNetcdfWriteOptions& options = {});

/// Read a stack NetCDF file written by writeStackNetcdf (or by anyone following the same
/// layout). Throws IoError (unreadable), ParseError (layout wrong: names the variable, the
/// attribute and what was expected) or ValueError (invalid stacks, sizes the file cannot
/// justify). The result is validated and bit-identical to what was written.
StackGrid readStackNetcdf(const std::filesystem::path& path);

/// Options of the stack NetCDF reader.
struct StackNetcdfReadOptions {
    /// Largest interval count stored with 32-bit offsets (a parameter for tests only, like
    /// StackBuildOptions::narrowOffsetLimit).
    std::uint64_t narrowOffsetLimit = UINT32_MAX;
};

/// readStackNetcdf with options.
StackGrid readStackNetcdf(const std::filesystem::path& path,
                          const StackNetcdfReadOptions& options);

/// True if `path` is a NetCDF file with the global attribute strata_format = "sbrt-stacks".
bool isStackNetcdf(const std::filesystem::path& path);

} // namespace strata::io
