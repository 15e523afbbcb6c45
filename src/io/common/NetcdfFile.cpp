#include "io/common/NetcdfFile.hpp"

#include "io/common/ClassicHeader.hpp"

#include "strata/util/Error.hpp"

#include <system_error>

namespace strata::io {

void ncCheck(int status, const std::filesystem::path& file, const std::string& what) {
    if (status == NC_NOERR) return;
    throw IoError(file.string() + ": " + what + ": " + nc_strerror(status));
}

NetcdfFile NetcdfFile::openRead(const std::filesystem::path& path) {
    // A missing file or a directory is not classic NetCDF; the overload names it.
    return openRead(path, detail::inspectClassicHeader(path));
}

NetcdfFile NetcdfFile::openRead(const std::filesystem::path& path,
                                const detail::ClassicHeader& inspected) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw IoError(path.string() + ": is a directory, expected a NetCDF file");
    detail::refuseInvalidClassicHeader(path, inspected);
    int id = -1;
    int status = nc_open(path.c_str(), NC_NOWRITE, &id);
    if (status != NC_NOERR)
        throw IoError(path.string() + ": not a readable NetCDF file (" + nc_strerror(status) +
                      ")");
    return NetcdfFile(id, path);
}

NetcdfFile NetcdfFile::createNetcdf4(const std::filesystem::path& path,
                                     const std::filesystem::path& displayName) {
    int id = -1;
    ncCheck(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), displayName,
            "cannot create NetCDF-4 file");
    return NetcdfFile(id, displayName);
}

NetcdfFile::NetcdfFile(NetcdfFile&& other) noexcept
    : m_id(other.m_id), m_name(std::move(other.m_name)), m_owned(other.m_owned) {
    other.m_id = -1;
}

NetcdfFile::~NetcdfFile() {
    if (m_id >= 0 && m_owned) nc_close(m_id);
}

void NetcdfFile::close() {
    int id = m_id;
    m_id = -1;
    if (id >= 0 && m_owned) ncCheck(nc_close(id), m_name, "cannot finish writing");
}

void NetcdfFile::checksum(int varId) const {
    if (varDims(varId).empty()) return;
    check(nc_def_var_fletcher32(m_id, varId, NC_FLETCHER32),
          "cannot set a checksum on variable " + varName(varId));
}

void NetcdfFile::checkRead(int status, int varId) const {
    if (status == NC_NOERR) return;
    const std::string name = varName(varId);
    int fletcher32 = 0;
    // A chunk whose bytes changed fails HDF5's checksum before it is decompressed, and HDF5
    // reports it to libnetcdf only as a generic HDF error: name the likely cause.
    if (status == NC_EHDFERR && nc_inq_var_fletcher32(m_id, varId, &fletcher32) == NC_NOERR &&
        fletcher32)
        throw IoError(m_name.string() + ": variable '" + name +
                      "': checksum error (its data does not match the Fletcher32 checksum "
                      "written with it, or its storage is damaged): the file was damaged after "
                      "it was written; restore it from a copy");
    throw IoError(m_name.string() + ": cannot read variable " + name + ": " + nc_strerror(status));
}

std::optional<int> NetcdfFile::findVar(const std::string& name) const {
    int v = -1;
    if (nc_inq_varid(m_id, name.c_str(), &v) != NC_NOERR) return std::nullopt;
    return v;
}

std::optional<int> NetcdfFile::findDim(const std::string& name) const {
    int d = -1;
    if (nc_inq_dimid(m_id, name.c_str(), &d) != NC_NOERR) return std::nullopt;
    return d;
}

std::size_t NetcdfFile::dimLength(int dimId) const {
    std::size_t len = 0;
    check(nc_inq_dimlen(m_id, dimId, &len), "cannot read a dimension length");
    return len;
}

std::string NetcdfFile::dimName(int dimId) const {
    char name[NC_MAX_NAME + 1] = {};
    check(nc_inq_dimname(m_id, dimId, name), "cannot read a dimension name");
    return name;
}

std::string NetcdfFile::varName(int varId) const {
    char name[NC_MAX_NAME + 1] = {};
    check(nc_inq_varname(m_id, varId, name), "cannot read a variable name");
    return name;
}

std::vector<int> NetcdfFile::varDims(int varId) const {
    int ndims = 0;
    check(nc_inq_varndims(m_id, varId, &ndims), "cannot read the dimensions of a variable");
    std::vector<int> dims(static_cast<std::size_t>(ndims));
    if (ndims > 0) check(nc_inq_vardimid(m_id, varId, dims.data()), "cannot read dimension ids");
    return dims;
}

nc_type NetcdfFile::varType(int varId) const {
    nc_type t = NC_NAT;
    check(nc_inq_vartype(m_id, varId, &t), "cannot read the type of a variable");
    return t;
}

std::optional<std::string> NetcdfFile::textAttribute(int varId, const std::string& name) const {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(m_id, varId, name.c_str(), &t, &len) != NC_NOERR) return std::nullopt;
    if (t == NC_CHAR) {
        std::string s(len, '\0');
        if (len) check(nc_get_att_text(m_id, varId, name.c_str(), s.data()), "cannot read attribute " + name);
        while (!s.empty() && s.back() == '\0') s.pop_back();
        return s;
    }
    if (t == NC_STRING && len == 1) {
        char* value = nullptr;
        check(nc_get_att_string(m_id, varId, name.c_str(), &value), "cannot read attribute " + name);
        std::string s = value ? value : "";
        nc_free_string(1, &value);
        return s;
    }
    return std::nullopt;
}

std::optional<std::vector<double>> NetcdfFile::numberAttribute(int varId,
                                                               const std::string& name) const {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(m_id, varId, name.c_str(), &t, &len) != NC_NOERR) return std::nullopt;
    if (t == NC_CHAR || t == NC_STRING || t > NC_UINT64) return std::nullopt;
    std::vector<double> values(len);
    if (len) check(nc_get_att_double(m_id, varId, name.c_str(), values.data()), "cannot read attribute " + name);
    return values;
}

int NetcdfFile::format() const {
    int f = 0;
    check(nc_inq_format(m_id, &f), "cannot read the file format");
    return f;
}

} // namespace strata::io
