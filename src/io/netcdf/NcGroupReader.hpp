#pragma once
// Private to io/netcdf: checked reads from one group of a NetCDF file (the root or a
// netCDF-4 subgroup). Layout errors are ParseErrors giving the expected CDL declaration,
// inconsistent values ValueErrors; both start with the file name.

#include "io/common/NetcdfFile.hpp"

#include <optional>
#include <string>
#include <vector>

namespace strata::io {

/// The netCDF type as CDL spells it ("float", "uint64", ...).
std::string ncTypeName(nc_type type);

/// Reader of one group of an open file.
class NcGroupReader {
  public:
    /// Read `group` (a file or a NetcdfFile::group handle); `groupName` is empty for the root.
    NcGroupReader(NetcdfFile group, std::string groupName = {})
        : m_group(std::move(group)), m_groupName(std::move(groupName)) {}

    /// The group's handle.
    const NetcdfFile& file() const { return m_group; }
    /// The group's ncid.
    int id() const { return m_group.id(); }
    /// "<file>: ", the prefix of every message.
    std::string where() const { return m_group.name().string() + ": "; }
    /// Throw ParseError "<file>: [group 'G': ]what".
    [[noreturn]] void layoutError(const std::string& what) const;
    /// Throw ValueError "<file>: [group 'G': ]what".
    [[noreturn]] void valueError(const std::string& what) const;
    /// Subgroup `name` (ParseError if missing).
    NcGroupReader requireGroup(const std::string& name) const;
    /// Length of dimension `name` (ParseError if missing).
    std::size_t requireDim(const std::string& name) const;
    /// Id of variable `name`, which must have `type` and exactly the dimensions `dims`
    /// (ParseError giving the declaration found and the one expected).
    int requireVar(const std::string& name, nc_type type,
                   const std::vector<std::string>& dims) const;
    /// ParseError unless variable `var` holds exactly `count` values.
    void checkValueCount(int var, std::size_t count) const;
    /// One integer attribute of `var` (NC_GLOBAL: the group), if present (ParseError if it
    /// is not one integer).
    std::optional<long long> integerAttribute(int var, const char* name) const;
    /// One numeric attribute of `var` (ParseError if missing or not one number; `meaning`
    /// says what it is).
    double doubleAttribute(int var, const char* name, const char* meaning) const;
    /// True if the file is HDF5-based (compressed arrays), for checkDecodedSize.
    bool compressed() const;
    /// A whole variable of `count` values (its type and dimension names checked by
    /// requireVar, so the bytes come back unconverted). The dimension lengths are checked
    /// here: nc_get_var fills as many values as the variable holds, whatever the buffer.
    template <class T> std::vector<T> readColumn(int var, std::size_t count) const {
        checkValueCount(var, count);
        std::vector<T> values(count);
        if (count) m_group.checkRead(nc_get_var(id(), var, values.data()), var);
        return values;
    }

  private:
    std::string context() const;
    NetcdfFile m_group;
    std::string m_groupName;
};

} // namespace strata::io
