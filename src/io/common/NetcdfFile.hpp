#pragma once
// Private to io: RAII handle and error helpers over the netCDF C API.

#include <netcdf.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

namespace detail {
struct ClassicHeader;
}

/// Throw strata::IoError ("<file>: <what>: <netCDF message>") unless status is NC_NOERR.
void ncCheck(int status, const std::filesystem::path& file, const std::string& what);

/// An open netCDF file (closed by the destructor).
class NetcdfFile {
  public:
    /// Open for reading (throws IoError naming the file if missing or not netCDF, ParseError
    /// if it is classic NetCDF with a damaged or forged header: libnetcdf would allocate what
    /// such a header declares, gigabytes for a few hundred bytes).
    static NetcdfFile openRead(const std::filesystem::path& path);
    /// openRead of a file whose header inspectClassicHeader has walked already.
    static NetcdfFile openRead(const std::filesystem::path& path,
                               const detail::ClassicHeader& inspected);
    /// Create a NetCDF-4 file, clobbering (use an AtomicFile temp path).
    static NetcdfFile createNetcdf4(const std::filesystem::path& path,
                                    const std::filesystem::path& displayName);
    /// A handle on group `groupId` of this file (netCDF-4 groups are ncids of their own): every
    /// query below then works on that group; errors name this file. It does not close
    /// anything and is valid while this file is open.
    NetcdfFile group(int groupId) const { return NetcdfFile(groupId, m_name, false); }
    NetcdfFile(NetcdfFile&& other) noexcept;
    NetcdfFile& operator=(NetcdfFile&&) = delete;
    NetcdfFile(const NetcdfFile&) = delete;
    ~NetcdfFile();

    /// ncid.
    int id() const { return m_id; }
    /// The name to use in error messages.
    const std::filesystem::path& name() const { return m_name; }
    /// Check a status with this file's name.
    void check(int status, const std::string& what) const { ncCheck(status, m_name, what); }
    /// Turn on HDF5's Fletcher32 checksum of a variable being defined, so damage to its data
    /// after writing is reported as an error instead of read as values. Scalars cannot carry
    /// one (HDF5 filters need chunked storage) and are left as they are.
    void checksum(int varId) const;
    /// Check the status of reading variable `varId`'s data: an HDF5 error on a checksummed
    /// variable is reported as damage (the file changed after it was written), anything else
    /// as "cannot read variable NAME".
    void checkRead(int status, int varId) const;
    /// Close now, checking for errors (the destructor closes silently).
    void close();

    /// Variable id by name, if it exists.
    std::optional<int> findVar(const std::string& name) const;
    /// Dimension id by name, if it exists.
    std::optional<int> findDim(const std::string& name) const;
    /// Length of a dimension.
    std::size_t dimLength(int dimId) const;
    /// Name of a dimension.
    std::string dimName(int dimId) const;
    /// Name of a variable.
    std::string varName(int varId) const;
    /// Dimension ids of a variable, slowest first.
    std::vector<int> varDims(int varId) const;
    /// netCDF type of a variable.
    nc_type varType(int varId) const;
    /// A text attribute (varId may be NC_GLOBAL), if present and of type char or string.
    std::optional<std::string> textAttribute(int varId, const std::string& name) const;
    /// A numeric attribute as doubles, if present and numeric.
    std::optional<std::vector<double>> numberAttribute(int varId, const std::string& name) const;
    /// File format (NC_FORMAT_CLASSIC, NC_FORMAT_NETCDF4, ...).
    int format() const;

  private:
    NetcdfFile(int id, std::filesystem::path name, bool owned = true)
        : m_id(id), m_name(std::move(name)), m_owned(owned) {}
    int m_id = -1;
    std::filesystem::path m_name;
    bool m_owned = true; // false for a group handle: the file closes, not its groups

};

} // namespace strata::io
