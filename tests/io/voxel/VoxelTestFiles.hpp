#pragma once
// Test helpers of io/voxel: NetCDF voxel files written straight through the netCDF C API in
// any dimension order (GeoTOP's x, y, z with z fastest, CF's z, y, x, ...), so the reader is
// checked against files it did not write itself.

#include "strata/core/VoxelVolume.hpp"

#include <netcdf.h>

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace strata::test {

/// How a test file stores a volume.
struct NcLayout {
    std::string dims = "zyx";                     ///< file dimensions, slowest first
    std::array<bool, 3> descending{};             ///< per axis x, y, z: coordinates decrease
    int mode = NC_NETCDF4;                        ///< nc_create mode (0 = classic CDF-1)
    nc_type coordType = NC_DOUBLE;                ///< type of the coordinate variables
    bool corner = false;                          ///< coordinates are lower corners, not centres
    std::string variable = "lithok";              ///< name of the label variable
    std::map<std::string, std::string> coordText; ///< text attributes on every coordinate var
    std::optional<int> coordEpsgNumber;           ///< numeric `epsg` attribute on every coord var
    bool fillValue = true;                        ///< write _FillValue = volume.nodata if set
    bool flags = false;                           ///< write flag_values/flag_meanings (legend)
    bool resolution = false;                      ///< write a `resolution` attribute on each axis
    std::optional<std::string> crsWkt;            ///< grid_mapping "crs" variable with this crs_wkt
};

/// Write `volume` as a NetCDF file laid out as `layout`.
void writeTestNetcdf(const std::filesystem::path& path, const VoxelVolume& volume,
                     const NcLayout& layout);

/// Thin wrapper over the netCDF C API that fails the calling test on any error.
class NcBuilder {
  public:
    /// Create a file (mode as for nc_create).
    NcBuilder(const std::filesystem::path& path, int mode);
    ~NcBuilder();
    NcBuilder(const NcBuilder&) = delete;
    NcBuilder& operator=(const NcBuilder&) = delete;
    /// Define a dimension.
    int dim(const std::string& name, std::size_t length);
    /// Define a variable over dimensions (slowest first).
    int var(const std::string& name, nc_type type, const std::vector<int>& dims);
    /// Define a 1-D double coordinate variable `name(name)` with the given values.
    int coord(const std::string& name, const std::vector<double>& values);
    /// Put a text attribute.
    void text(int var, const std::string& name, const std::string& value);
    /// Put a numeric attribute of a type.
    void numbers(int var, const std::string& name, nc_type type, const std::vector<double>& values);
    /// Leave define mode and write the pending coordinate values.
    void endDef();
    /// Write a whole variable from memory in its own type.
    void put(int var, const void* data);
    /// Close the file (returns the netCDF status, so forged files may fail here).
    int close();
    /// ncid.
    int id() const { return m_id; }

  private:
    int m_id = -1;
    bool m_defining = true;
    std::vector<std::pair<int, std::vector<double>>> m_pending;
};

/// Assert that two volumes hold the same label at every voxel (whatever their orders), the
/// same nodata, and the same geometry to `relTol` relative.
void expectSameVoxels(const VoxelVolume& expected, const VoxelVolume& actual, double relTol = 1e-9);

/// Write a legend CSV of the GeoTOP lithoklasse legend (header, code,name,r,g,b).
void writeGeotopLegendCsv(const std::filesystem::path& path);

} // namespace strata::test
