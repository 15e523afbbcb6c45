// Choosing the categorical variable of a voxel NetCDF file and checking its type.

#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/util/Error.hpp"

#include <string>
#include <vector>

namespace strata::io::detail {

namespace {

std::optional<VoxelType> labelTypeOf(nc_type t) {
    switch (t) {
    case NC_BYTE:
        return VoxelType::Int8;
    case NC_UBYTE:
        return VoxelType::UInt8;
    case NC_SHORT:
        return VoxelType::Int16;
    case NC_USHORT:
        return VoxelType::UInt16;
    case NC_INT:
        return VoxelType::Int32;
    default:
        return std::nullopt;
    }
}

bool isIntegerType(nc_type t) {
    return t == NC_BYTE || t == NC_UBYTE || t == NC_SHORT || t == NC_USHORT || t == NC_INT ||
           t == NC_UINT || t == NC_INT64 || t == NC_UINT64;
}

std::string typeName(nc_type t) {
    switch (t) {
    case NC_BYTE:
        return "byte";
    case NC_UBYTE:
        return "ubyte";
    case NC_CHAR:
        return "char";
    case NC_SHORT:
        return "short";
    case NC_USHORT:
        return "ushort";
    case NC_INT:
        return "int";
    case NC_UINT:
        return "uint";
    case NC_INT64:
        return "int64";
    case NC_UINT64:
        return "uint64";
    case NC_FLOAT:
        return "float";
    case NC_DOUBLE:
        return "double";
    case NC_STRING:
        return "string";
    default:
        return "user-defined type " + std::to_string(t);
    }
}

std::string quotedList(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "'" : ", '") + n + "'";
    return s;
}

std::string dimList(const NetcdfFile& file, int varId) {
    std::string s;
    for (int d : file.varDims(varId))
        s += (s.empty() ? "" : ", ") + file.dimName(d);
    return "(" + s + ")";
}

LabelVariable checkedVariable(const NetcdfFile& file, int id) {
    LabelVariable v;
    v.id = id;
    v.name = file.varName(id);
    v.ncType = file.varType(id);
    const std::string where = file.name().string() + ": variable '" + v.name + "'";
    auto dims = file.varDims(id);
    if (dims.size() != 3)
        throw ParseError(where + " has " + std::to_string(dims.size()) + " dimension(s) " +
                         dimList(file, id) +
                         "; a voxel model needs a 3-D categorical variable over z, y and x");
    if (!isIntegerType(v.ncType))
        throw ParseError(where + " has type " + typeName(v.ncType) +
                         "; a categorical (material label) variable must have an integer type "
                         "(byte, ubyte, short, ushort or int)");
    auto type = labelTypeOf(v.ncType);
    if (!type)
        throw UnsupportedError(where + " has type " + typeName(v.ncType) +
                               "; supported label types are byte, ubyte, short, ushort and int");
    v.type = *type;
    return v;
}

} // namespace

const char* axisName(Axis axis) {
    switch (axis) {
    case Axis::X:
        return "x";
    case Axis::Y:
        return "y";
    case Axis::Z:
        return "z";
    }
    return "?";
}

nc_type netcdfType(VoxelType type) {
    switch (type) {
    case VoxelType::Int8:
        return NC_BYTE;
    case VoxelType::UInt8:
        return NC_UBYTE;
    case VoxelType::Int16:
        return NC_SHORT;
    case VoxelType::UInt16:
        return NC_USHORT;
    case VoxelType::Int32:
        return NC_INT;
    }
    return NC_NAT;
}

LabelVariable findLabelVariable(const NetcdfFile& file, const std::optional<std::string>& name) {
    int nvars = 0;
    file.check(nc_inq_nvars(file.id(), &nvars), "cannot list the variables");
    std::vector<std::string> integer3d, other3d;
    std::vector<int> integerIds;
    for (int id = 0; id < nvars; ++id) {
        if (file.varDims(id).size() != 3)
            continue;
        if (isIntegerType(file.varType(id))) {
            integer3d.push_back(file.varName(id));
            integerIds.push_back(id);
        } else {
            other3d.push_back(file.varName(id) + "' (" + typeName(file.varType(id)) + ")");
        }
    }
    const std::string where = file.name().string() + ": ";
    if (name) {
        auto id = file.findVar(*name);
        if (!id)
            throw ParseError(where + "no variable '" + *name + "'" +
                             (integer3d.empty()
                                  ? std::string("; the file has no integer 3-D variable")
                                  : "; integer 3-D variables: " + quotedList(integer3d)));
        return checkedVariable(file, *id);
    }
    if (integer3d.size() == 1)
        return checkedVariable(file, integerIds.front());
    if (integer3d.empty())
        throw ParseError(
            where + "no integer 3-D variable to read as material labels" +
            (other3d.empty() ? std::string() : " (3-D variables: " + quotedList(other3d) + ")") +
            "; a voxel model needs an integer variable over z, y and x");
    throw ParseError(where + "several integer 3-D variables (" + quotedList(integer3d) +
                     "); choose the categorical one with --var NAME");
}

} // namespace strata::io::detail
