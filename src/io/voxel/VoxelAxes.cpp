// Axis detection of a voxel NetCDF file: which dimension is x, y or z, and the regular
// geometry its coordinate variable describes (the rules of io/common/CfAxis, shared with the
// layer-model reader).

#include "io/common/CfAxis.hpp"
#include "io/common/InputLimits.hpp"
#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <string>

namespace strata::io::detail {

namespace {

Axis toAxis(CfAxisRole role) {
    return role == CfAxisRole::X ? Axis::X : role == CfAxisRole::Y ? Axis::Y : Axis::Z;
}

/// The coordinate variable of a dimension: the 1-D variable named like it (CF), else any
/// 1-D variable over it that declares an axis.
FileAxis describeDimension(const NetcdfFile& file, const LabelVariable& label, int dim) {
    FileAxis a;
    a.length = file.dimLength(dim);
    const std::string dimName = file.dimName(dim);
    const std::string where = file.name().string() + ": variable '" + label.name + "'";
    if (a.length == 0)
        throw ParseError(where + ": dimension '" + dimName + "' has length 0");
    if (a.length > UINT32_MAX)
        throw ParseError(where + ": dimension '" + dimName + "' has " + std::to_string(a.length) +
                         " cells, more than 2^32 - 1");
    auto isOver = [&](int v) { return file.varDims(v) == std::vector<int>{dim}; };
    if (auto v = file.findVar(dimName); v && isOver(*v)) {
        a.coordVar = *v;
    } else {
        int nvars = 0;
        file.check(nc_inq_nvars(file.id(), &nvars), "cannot list the variables");
        for (int id = 0; id < nvars && a.coordVar < 0; ++id)
            if (isOver(id) && file.textAttribute(id, "axis"))
                a.coordVar = id;
    }
    if (a.coordVar < 0)
        throw ParseError(where + ": dimension '" + dimName +
                         "' has no coordinate variable (a "
                         "1-D variable '" +
                         dimName + "(" + dimName + ")' of cell centres)");
    a.coordName = file.varName(a.coordVar);
    auto role = cfAxisRole(file, a.coordVar, a.coordName);
    if (!role)
        throw ParseError(file.name().string() + ": coordinate variable '" + a.coordName +
                         "': cannot tell whether it is x, y or z; give it an axis attribute "
                         "(X, Y or Z)");
    a.role = toAxis(*role);
    return a;
}

/// Refuse label arrays the file cannot hold before anything is allocated.
void checkLabelBytes(const NetcdfFile& file, const ClassicHeader& header,
                     const LabelVariable& label, const std::vector<int>& dims, bool compressed) {
    const std::string what = "variable '" + label.name + "'";
    const std::string where = file.name().string() + ": " + what;
    try {
        std::uint64_t labels = 1;
        for (int d : dims)
            labels = checkedProduct({labels, file.dimLength(d)}, where.c_str());
        auto bytes = checkedProduct({labels, voxelTypeSize(label.type)}, where.c_str());
        checkDecodedSize(file.name(), bytes, compressed, what.c_str());
    } catch (const ValueError& e) {
        throw ParseError(e.what());
    }
    if (header.status != ClassicHeader::Status::Valid)
        return;
    // netCDF zero-fills reads past the end of a classic file: check its extent ourselves.
    std::error_code ec;
    auto size = std::filesystem::file_size(file.name(), ec);
    if (!ec && header.dataEnd > size)
        throw ParseError(file.name().string() + ": the file is truncated: its header declares " +
                         std::to_string(header.dataEnd) + " bytes of data but the file has only " +
                         std::to_string(size));
}

} // namespace

std::array<FileAxis, 3> readAxes(const NetcdfFile& file, const ClassicHeader& header,
                                 const LabelVariable& variable, CoordinateMode mode,
                                 VoxelGeometry& geometry) {
    const int format = file.format();
    const bool compressed = format == NC_FORMAT_NETCDF4 || format == NC_FORMAT_NETCDF4_CLASSIC;
    auto dimIds = file.varDims(variable.id);
    checkLabelBytes(file, header, variable, dimIds, compressed);
    std::array<FileAxis, 3> dims;
    for (std::size_t p = 0; p < 3; ++p) {
        dims[p] = describeDimension(file, variable, dimIds[p]);
        for (std::size_t q = 0; q < p; ++q)
            if (dims[q].role == dims[p].role)
                throw ParseError(file.name().string() + ": variable '" + variable.name +
                                 "': coordinate variables '" + dims[q].coordName + "' and '" +
                                 dims[p].coordName + "' are both the " + axisName(dims[p].role) +
                                 " axis");
    }
    for (auto& a : dims) {
        auto values = readCfCoordinates(file, a.coordVar, a.coordName, a.length, compressed);
        CfAxisRules rules;
        rules.centres = mode == CoordinateMode::Centre;
        rules.compressed = compressed;
        // MODFLOW's global column / row widths, as the layer-model reader reads them.
        rules.globalCellSize = a.role == Axis::X ? "delr" : a.role == Axis::Y ? "delc" : nullptr;
        auto fit = fitCfAxis(file, a.coordVar, a.coordName, std::move(values), rules);
        a.descending = fit.descending;
        const auto n = std::uint32_t(a.length);
        switch (a.role) {
        case Axis::X:
            geometry.grid.x0 = fit.origin, geometry.grid.dx = fit.spacing, geometry.grid.nx = n;
            break;
        case Axis::Y:
            geometry.grid.y0 = fit.origin, geometry.grid.dy = fit.spacing, geometry.grid.ny = n;
            break;
        case Axis::Z:
            geometry.zBase = fit.origin, geometry.dz = fit.spacing, geometry.nz = n;
            break;
        }
    }
    return dims;
}

} // namespace strata::io::detail
