#pragma once
// Private to io/netcdf: defining and writing the variables of one netCDF-4 group (the root
// or a subgroup) the way every Strata NetCDF writer does: checksummed, chunked, deflated.

#include "io/common/NetcdfFile.hpp"
#include "strata/util/Progress.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace strata::io {

/// Values per HDF5 chunk of the long 1-D arrays: 2-4 MB, small enough for the default chunk
/// cache, large enough that deflate works well and the chunk index stays small.
inline constexpr std::size_t kChunkValues = std::size_t(1) << 20;
/// Values per write call: whole chunks, so every chunk is compressed once.
inline constexpr std::size_t kWriteBlock = 4 * kChunkValues;

/// The "writing" progress of one file: the share of its values written so far. One counter
/// for every NetCDF writer, so that they all report alike: 0 first, 1 last, rising between.
class WriteProgress {
  public:
    /// Report to `progress` (may be empty: nothing is reported).
    explicit WriteProgress(ProgressFn progress) : m_progress(std::move(progress)) {}
    /// Expect `total` values in all and report 0.
    void start(std::uint64_t total);
    /// `values` more were written: report the share done.
    void advance(std::uint64_t values);
    /// Report 1 unless the writes already got there (nothing reported for a total of 0).
    void finish();

  private:
    ProgressFn m_progress;
    std::uint64_t m_total = 0, m_done = 0;
};

/// Writer of one group of a NetCDF-4 file in define mode (then data mode for the writes).
class NcGroupWriter {
  public:
    /// Write into `group` (a file or a NetcdfFile::group handle), deflating at `deflateLevel`.
    NcGroupWriter(NetcdfFile group, int deflateLevel)
        : m_group(std::move(group)), m_deflateLevel(deflateLevel) {}

    /// The group's handle.
    const NetcdfFile& file() const { return m_group; }
    /// The group's ncid.
    int id() const { return m_group.id(); }
    /// Define a subgroup `name`, written at the same deflate level.
    NcGroupWriter defineGroup(const char* name) const;
    /// Put a text attribute on `var` (NC_GLOBAL: the group).
    void putText(int var, const char* name, const std::string& value) const;
    /// Put a double attribute.
    void putDouble(int var, const char* name, double value) const;
    /// Put one integer attribute of netCDF type `type`.
    void putInt(int var, const char* name, long long value, nc_type type = NC_INT) const;
    /// Define a dimension of `length` (0 becomes NC_UNLIMITED, read back as length 0).
    int defineDim(const char* name, std::size_t length) const;
    /// Define a variable with a Fletcher32 checksum (scalars excepted, see NetcdfFile).
    int defineVar(const std::string& name, nc_type type, std::vector<int> dims) const;
    /// Chunk a 1-D variable of `length` values and deflate it (with shuffle) unless the level
    /// is 0; a zero length stays contiguous, as HDF5 cannot chunk it.
    void compress(int var, std::size_t length) const;
    /// defineVar + compress for a 1-D array over `dim` of `length` values.
    int defineArray(const std::string& name, nc_type type, int dim, std::size_t length) const;
    /// Write `count` values of `valueBytes` bytes each (memory of the variable's own type) in
    /// blocks of whole chunks, advancing `progress` (if given) after each block.
    void writeColumn(int var, const void* data, std::size_t count, std::size_t valueBytes,
                     WriteProgress* progress = nullptr) const;

  private:
    NetcdfFile m_group;
    int m_deflateLevel = 0;
};

} // namespace strata::io
