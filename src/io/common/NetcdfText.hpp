#pragma once
// Private to io: string variables as fixed-length char arrays. HDF5 1.10 reads variable-length
// strings through its global heap, where a damaged file crashes the library (H5HG_read) instead
// of failing; char arrays are plain data, checksummed like every other variable, and are what
// CF and netCDF-3 readers expect.

#include "io/common/NetcdfFile.hpp"

#include <string>
#include <vector>

namespace strata::io {

/// Suffix of the string-length dimension of a char-array variable: "<var>_strlen".
inline constexpr const char* kStrlenSuffix = "_strlen";

/// Define `name(dim, name_strlen)` as NC_CHAR, wide enough for the longest of `values` (at
/// least 1), chunked and checksummed; returns the variable id (write it with putStrings).
int defineStrings(const NetcdfFile& file, const std::string& name, int dim,
                  const std::vector<std::string>& values);

/// Write `values` into a variable made by defineStrings, each padded with NULs to the width.
void putStrings(const NetcdfFile& file, int var, const std::vector<std::string>& values);

/// Read `count` strings from a 1-D NC_STRING variable (older Strata files) or a 2-D NC_CHAR
/// variable (the NUL padding removed). The char data read is
/// bounded by what the file can hold, so a forged string length cannot allocate without bound.
std::vector<std::string> readStrings(const NetcdfFile& file, int var, std::size_t count);

} // namespace strata::io
