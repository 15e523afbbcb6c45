#pragma once
// Private to io (NetcdfFile::openRead, so every NetCDF reader, and format detection): a check of
// classic (CDF-1, CDF-2, CDF-5) NetCDF headers. The netCDF
// library trusts them too much: it reads a truncated classic file without error (zero-filling
// past the end) and allocates whatever name length a forged header declares, so the reader
// walks the header itself first.

#include <cstdint>
#include <filesystem>
#include <string>

namespace strata::io::detail {

/// What the walk over a classic header found.
struct ClassicHeader {
    /// Outcome of the walk.
    enum class Status {
        NotClassic, ///< not a CDF file (NetCDF-4/HDF5, missing, or not NetCDF at all)
        Unchecked,  ///< not understood here (or longer than the part read): nothing is known
        Invalid,    ///< the header runs past the end of the file, or is forged (see `pastEnd`)
        Valid,      ///< parsed: `dataEnd` is known
    };
    Status status = Status::NotClassic; ///< outcome
    std::uint64_t dataEnd = 0;          ///< byte offset where the last variable's data end
    std::string problem;                ///< for Invalid: what is wrong
    /// For Invalid: the header runs past the end of the file (truncated); false for a header
    /// no NetCDF writer makes, e.g. a variable on a dimension id that is not defined.
    bool pastEnd = false;
};

/// Walk the header of a file (bounds-checked, no allocation beyond its first few megabytes).
ClassicHeader inspectClassicHeader(const std::filesystem::path& path);

/// Throw ParseError naming the file and the problem if the walk found the header Invalid.
void refuseInvalidClassicHeader(const std::filesystem::path& path, const ClassicHeader& header);

} // namespace strata::io::detail
