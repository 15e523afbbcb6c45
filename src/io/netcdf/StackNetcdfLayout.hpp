#pragma once
// Private to io/netcdf: the names of the stack NetCDF layout, shared by the writer and the
// reader so both agree on one spelling.

#include <cstdint>
#include <string>
#include <string_view>

namespace strata::io::stacknc {

/// Value of the global attribute strata_format that marks a stack file.
inline constexpr const char* kFormatName = "sbrt-stacks";
/// Version of the layout this code writes and reads.
inline constexpr int kFormatVersion = 1;

// Dimension names. The material table dimension is not called "material" because the
// per-interval variable already has that name: a variable named like a dimension it does not
// use confuses xarray (it takes it for a coordinate) and netCDF-4 has to rename it internally.
inline constexpr const char* kDimX = "x";
inline constexpr const char* kDimY = "y";
inline constexpr const char* kDimCell = "cell";
inline constexpr const char* kDimInterval = "interval";
inline constexpr const char* kDimMaterial = "material_table";
inline constexpr const char* kDimRgb = "rgb";

// Variable names.
inline constexpr const char* kVarX = "x";
inline constexpr const char* kVarY = "y";
inline constexpr const char* kVarZBase = "z_base";
inline constexpr const char* kVarCrs = "crs";
inline constexpr const char* kVarStackSize = "stack_size";
inline constexpr const char* kVarMaterial = "material";
inline constexpr const char* kVarTop = "top";
inline constexpr const char* kVarCellFlags = "cell_flags";
inline constexpr const char* kVarMaterialId = "material_id";
inline constexpr const char* kVarMaterialName = "material_name";
inline constexpr const char* kVarMaterialCode = "material_code";
inline constexpr const char* kVarMaterialColor = "material_color";
inline constexpr const char* kVarMaterialHasColor = "material_has_color";
/// Prefix of per-interval property variables; the exact name is in kAttProperty.
inline constexpr const char* kPropertyPrefix = "property_";

// Attribute names.
inline constexpr const char* kAttFormat = "strata_format";
inline constexpr const char* kAttFormatVersion = "strata_format_version";
inline constexpr const char* kAttProperty = "strata_property";
inline constexpr const char* kAttSrsId = "srs_id";
inline constexpr const char* kAttVoxelDz = "voxel_source_dz";
inline constexpr const char* kAttVoxelNz = "voxel_source_nz";
inline constexpr const char* kAttVoxelType = "voxel_source_type";
inline constexpr const char* kAttVoxelNodata = "voxel_source_nodata";

/// Largest stack the int32 count variable can describe.
inline constexpr std::uint64_t kMaxStackSize = 2147483647u;

/// A word legal in a CF flag_meanings list (CF 1.8 section 3.5: letters, digits and
/// "_-.+@"); every other character, and each whole UTF-8 sequence, becomes '_'. Empty
/// names become "material_<id>" so the list keeps one word per flag value.
std::string cfFlagWord(std::string_view name, std::uint64_t id);

/// A portable variable name for a property: "property_" + the name with every character
/// outside [A-Za-z0-9_] replaced by '_'.
std::string propertyVarName(std::string_view property);

/// The EPSG code of an SRS identifier of the exact form "EPSG:<digits>", or -1.
long long epsgCode(std::string_view srs);

} // namespace strata::io::stacknc
