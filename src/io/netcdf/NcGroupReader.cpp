#include "io/netcdf/NcGroupReader.hpp"

#include "strata/util/Error.hpp"

namespace strata::io {

namespace {
bool isIntegerType(nc_type t) {
    return t == NC_BYTE || t == NC_SHORT || t == NC_INT || t == NC_UBYTE || t == NC_USHORT ||
           t == NC_UINT || t == NC_INT64 || t == NC_UINT64;
}

/// The declaration of a variable as CDL, for messages: "float top(interval)".
std::string declaration(const std::string& name, nc_type type,
                        const std::vector<std::string>& dims) {
    std::string s = ncTypeName(type) + " " + name;
    if (dims.empty()) return s;
    s += "(";
    for (std::size_t k = 0; k < dims.size(); ++k) s += (k ? ", " : "") + dims[k];
    return s + ")";
}
} // namespace

std::string ncTypeName(nc_type t) {
    switch (t) {
    case NC_BYTE: return "byte";
    case NC_CHAR: return "char";
    case NC_SHORT: return "short";
    case NC_INT: return "int";
    case NC_FLOAT: return "float";
    case NC_DOUBLE: return "double";
    case NC_UBYTE: return "ubyte";
    case NC_USHORT: return "ushort";
    case NC_UINT: return "uint";
    case NC_INT64: return "int64";
    case NC_UINT64: return "uint64";
    case NC_STRING: return "string";
    default: return "type " + std::to_string(t);
    }
}

std::string NcGroupReader::context() const {
    return m_groupName.empty() ? where() : where() + "group '" + m_groupName + "': ";
}

void NcGroupReader::layoutError(const std::string& what) const {
    throw ParseError(context() + what);
}

void NcGroupReader::valueError(const std::string& what) const {
    throw ValueError(context() + what);
}

NcGroupReader NcGroupReader::requireGroup(const std::string& name) const {
    int group = -1;
    if (nc_inq_grp_ncid(id(), name.c_str(), &group) != NC_NOERR)
        layoutError("group '" + name + "' is missing");
    const std::string path = m_groupName.empty() ? name : m_groupName + "/" + name;
    return NcGroupReader(m_group.group(group), path);
}

std::size_t NcGroupReader::requireDim(const std::string& name) const {
    auto dim = m_group.findDim(name);
    if (!dim) layoutError("dimension '" + name + "' is missing");
    return m_group.dimLength(*dim);
}

int NcGroupReader::requireVar(const std::string& name, nc_type type,
                              const std::vector<std::string>& dims) const {
    const std::string expected = "expected " + declaration(name, type, dims);
    auto var = m_group.findVar(name);
    if (!var) layoutError("variable '" + name + "' is missing; " + expected);
    std::vector<std::string> actual;
    for (int d : m_group.varDims(*var)) actual.push_back(m_group.dimName(d));
    nc_type actualType = m_group.varType(*var);
    if (actualType != type || actual != dims)
        layoutError("variable '" + name + "' is " + declaration(name, actualType, actual) + "; " +
                    expected);
    return *var;
}

void NcGroupReader::checkValueCount(int var, std::size_t count) const {
    std::uint64_t values = 1;
    std::string shape;
    for (int d : m_group.varDims(var)) {
        const std::size_t n = m_group.dimLength(d);
        values = n != 0 && values > UINT64_MAX / n ? UINT64_MAX : values * n;
        shape += (shape.empty() ? "" : " x ") + m_group.dimName(d) + " = " + std::to_string(n);
    }
    if (values != count)
        layoutError("variable '" + m_group.varName(var) + "' has dimensions " + shape +
                    "; expected " + std::to_string(count) + " values");
}

std::optional<long long> NcGroupReader::integerAttribute(int var, const char* name) const {
    nc_type type = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(id(), var, name, &type, &len) != NC_NOERR) return std::nullopt;
    const std::string owner =
        var == NC_GLOBAL ? "global attribute " : "attribute " + m_group.varName(var) + ":";
    if (!isIntegerType(type) || len != 1)
        layoutError(owner + name + " is " + ncTypeName(type) +
                    (len == 1 ? "" : " x " + std::to_string(len)) + "; expected one integer");
    long long value = 0;
    m_group.check(nc_get_att_longlong(id(), var, name, &value),
                  std::string("cannot read attribute ") + name);
    return value;
}

double NcGroupReader::doubleAttribute(int var, const char* name, const char* meaning) const {
    auto value = m_group.numberAttribute(var, name);
    const std::string owner =
        var == NC_GLOBAL ? "global attribute " : "attribute " + m_group.varName(var) + ":";
    if (!value || value->size() != 1)
        layoutError(owner + name + " is missing or not one number; expected a double, " +
                    meaning);
    return (*value)[0];
}

bool NcGroupReader::compressed() const {
    const int format = m_group.format();
    return format == NC_FORMAT_NETCDF4 || format == NC_FORMAT_NETCDF4_CLASSIC;
}

} // namespace strata::io
