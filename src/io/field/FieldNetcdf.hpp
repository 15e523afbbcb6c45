#pragma once
// Private to io/field: the pieces every field NetCDF writer shares: define helpers, CF x / y
// axes with the grid mapping of an SRS, variable names from free text, the path of a section.

#include "io/common/NetcdfFile.hpp"
#include "strata/core/Grid2D.hpp"
#include "strata/field/GridRaster.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::io::detail {

/// A NetCDF-4 file being defined and written under an AtomicFile.
class FieldNcWriter {
  public:
    /// Wraps an open file.
    explicit FieldNcWriter(NetcdfFile& file) : m_file(file) {}
    /// Define a dimension.
    int dim(const char* name, std::size_t length);
    /// Define a variable over `dims` (slowest first); deflated and checksummed when it has any.
    int var(const std::string& name, nc_type type, std::vector<int> dims);
    /// Define `name(dim, name_strlen)` as a fixed-length char array holding `values` (written
    /// when define mode ends; see io/common/NetcdfText.hpp for why not NC_STRING).
    int strings(const std::string& name, int dim, const std::vector<std::string>& values);
    /// A text attribute (var may be NC_GLOBAL).
    void text(int var, const char* name, const std::string& value);
    /// A double attribute.
    void number(int var, const char* name, double value);
    /// The crs variable for `srs` (grid_mapping attributes, srs_id, epsg_code), or -1 for
    /// an empty SRS.
    int crs(const std::string& srs);
    /// Point a data variable at the crs variable (no-op for -1).
    void gridMapping(int var, int crsVar);
    /// x(x) and y(y) cell-centre coordinate variables of `grid`; returns {x dim, y dim}.
    std::pair<int, int> horizontalAxes(const Grid2D& grid);
    /// Leave define mode.
    void endDefine();
    /// Write a whole variable from doubles / ushorts.
    void put(int var, const std::vector<double>& values);
    void put(int var, const std::vector<unsigned short>& values);
    /// The file.
    NetcdfFile& file() { return m_file; }

  private:
    NetcdfFile& m_file;
    std::vector<std::function<void()>> m_pending;
    Grid2D m_grid;
};

/// A NetCDF variable name from free text: [A-Za-z0-9_], starting with a letter; `fallback` when
/// nothing is left; a name in `reserved` gets "_value" appended.
std::string ncVariableName(std::string_view text, const std::string& fallback,
                           const std::vector<std::string>& reserved);

/// Create `path` atomically as NetCDF-4 and run `write` on it (errors name `path`).
void writeNetcdfAtomically(const std::filesystem::path& path,
                           const std::function<void(FieldNcWriter&)>& write);

/// The map point of each column centre of a section (empty for a slice).
std::vector<field::MapPoint> sectionColumnPoints(const field::MaterialRaster& raster);

} // namespace strata::io::detail
