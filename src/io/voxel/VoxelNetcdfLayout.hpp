#pragma once
// Private to io/voxel: what the voxel NetCDF reader learns about a file before it reads a
// label, shared by the volume reader and the slab-by-slab stack reader so both agree on the
// geometry, the nodata label and the legend.

#include "io/common/NetcdfFile.hpp"
#include "io/common/ClassicHeader.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strata::io::detail {

/// A volume axis.
enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

/// Name of an axis for messages ("x", "y", "z").
const char* axisName(Axis axis);

/// One dimension of the categorical variable, as the file stores it.
struct FileAxis {
    Axis role = Axis::X;     ///< the volume axis this dimension runs along
    std::size_t length = 0;  ///< number of cells along it
    bool descending = false; ///< coordinates decrease with the file index (flip on read)
    int coordVar = -1;       ///< id of its coordinate variable
    std::string coordName;   ///< name of its coordinate variable
};

/// The categorical variable chosen by the reader.
struct LabelVariable {
    int id = -1;                       ///< variable id
    std::string name;                  ///< variable name
    nc_type ncType = NC_NAT;           ///< its netCDF type
    VoxelType type = VoxelType::UInt8; ///< the matching label type
};

/// Everything the reader needs to read the labels of a file.
struct VoxelFileLayout {
    LabelVariable variable;             ///< the categorical variable
    std::array<FileAxis, 3> dims;       ///< its dimensions, slowest first
    VoxelGeometry geometry;             ///< cell edges, SRS, vertical axis
    std::optional<std::int64_t> nodata; ///< from _FillValue / missing_value
    Legend legend;                      ///< from flag attributes and/or the legend CSV
    /// Number of labels in one index of the slowest dimension.
    std::size_t sliceLabels() const { return dims[1].length * dims[2].length; }
};

/// The netCDF type of a label type.
nc_type netcdfType(VoxelType type);

/// Pick the categorical variable (options.variable or the only integer 3-D one).
LabelVariable findLabelVariable(const NetcdfFile& file, const std::optional<std::string>& name);

/// Open a voxel file for reading, refusing a classic header that runs past the end of the
/// file before the netCDF library allocates what it declares; `header` receives the walk.
NetcdfFile openVoxelFile(const std::filesystem::path& path, ClassicHeader& header);

/// Recognise the x, y, z axes of the variable, read and check their coordinates, and fill
/// the geometry (without SRS). Checks the size of the labels against the file (and the data
/// extent of a classic header) before anything is allocated.
std::array<FileAxis, 3> readAxes(const NetcdfFile& file, const ClassicHeader& header,
                                 const LabelVariable& variable, CoordinateMode mode,
                                 VoxelGeometry& geometry);

/// The SRS identifier of the variable (grid_mapping, a crs variable, or `epsg` attributes on
/// the coordinate variables); empty if the file names none.
std::string readSrs(const NetcdfFile& file, const LabelVariable& variable,
                    const std::array<FileAxis, 3>& dims);

/// The nodata label of the variable from _FillValue or missing_value.
std::optional<std::int64_t> readNodata(const NetcdfFile& file, const LabelVariable& variable);

/// The legend of the variable (flag_values / flag_meanings / flag_colors / material_name),
/// merged with a legend CSV if one is given.
Legend readFileLegend(const NetcdfFile& file, const LabelVariable& variable,
                      const std::optional<std::filesystem::path>& legendCsv);

/// Open-file inspection: variable, axes, geometry, SRS, nodata, legend.
VoxelFileLayout inspectVoxelFile(const NetcdfFile& file, const ClassicHeader& header,
                                 const VoxelNetcdfReadOptions& options);

/// The exact material names our writer keeps beside flag_meanings (one per flag value), and
/// their dimension; older files hold them as the NC_STRING attribute material_names.
inline constexpr const char* kVoxelNameVar = "material_name";
/// The dimension of kVoxelNameVar (one entry per flag value).
inline constexpr const char* kVoxelNameTableDim = "material_table";

/// Number of a text as an integer, if the whole (trimmed) text is one.
std::optional<std::int64_t> parseInteger(std::string_view text);

} // namespace strata::io::detail
