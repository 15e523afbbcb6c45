#pragma once
// Private to io/netcdf: the root-group header shared by stack and QuadStack files: the
// globals (format, grid, voxel source), the x/y CF coordinates, z_base, the crs grid mapping
// and the material table. Each format adds its own variables after it.

#include "io/netcdf/NcGroupReader.hpp"
#include "io/netcdf/NcGroupWriter.hpp"
#include "strata/core/StackGrid.hpp"

#include <filesystem>
#include <functional>
#include <optional>

namespace strata::io::stacknc {

/// What marks one kind of Strata NetCDF file.
struct FileFormat {
    const char* name;    ///< value of the global attribute strata_format
    int version;         ///< value of strata_format_version this code writes and reads
    const char* kind;    ///< the kind in messages: "stack", "QuadStack"
    const char* title;   ///< global attribute title
    const char* comment; ///< global attribute comment: how the layout works
};

/// The contents of the header.
struct Header {
    Grid2D grid;                             ///< the horizontal grid
    double zBase = 0.0;                      ///< base of every stack, metres above the datum
    MaterialTable materials;                 ///< the material table
    std::optional<VoxelSource> voxelSource;  ///< the source voxel grid, if any
};

/// Writer of the header into the root group, in steps so that a format can define its own
/// dimensions between them (the stack file keeps its historical dimension order).
class HeaderWriter {
  public:
    /// Write `header` (whose parts must outlive the writer) through `root`.
    HeaderWriter(const NcGroupWriter& root, const Header& header)
        : m_root(root), m_header(header) {}
    /// All of the define steps in order.
    void define(const FileFormat& format) {
        defineGlobals(format);
        defineGridDims();
        defineGridVars();
        defineMaterials();
    }
    /// The global attributes.
    void defineGlobals(const FileFormat& format);
    /// Dimensions x, y and cell (= x * y).
    void defineGridDims();
    /// Variables x, y (CF coordinates), z_base and crs (if the grid has an SRS).
    void defineGridVars();
    /// The material_* table.
    void defineMaterials();
    /// The id of dimension cell.
    int cellDim() const { return m_dimCell; }
    /// Point a data variable at the grid mapping (when there is one).
    void pointToCrs(int var) const;
    /// CF flag_values / flag_meanings of variable `var` of `group` holding material ids;
    /// `star` adds the value of the QuadStack *-interval (meaning "star_interval").
    void putMaterialFlags(const NcGroupWriter& group, int var,
                          std::optional<MaterialId> star = std::nullopt) const;
    /// Define cell_flags(cell), one CellFlag byte per cell (the caller writes it).
    int defineCellFlags() const;
    /// Write the header's variables (in data mode).
    void write() const;

  private:
    const NcGroupWriter& m_root;
    const Header& m_header;
    bool m_hasCrs = false;
    int m_dimCell = -1, m_dimMaterial = -1;
    int m_varX = -1, m_varY = -1, m_varZBase = -1, m_varCrs = -1;
    int m_varId = -1, m_varName = -1, m_varCode = -1, m_varColor = -1, m_varHasColor = -1;
};

/// ValueError "<where>deflate level N is not in 0-9" unless 0 <= level <= 9.
void checkDeflateLevel(int level, const std::string& where);

/// Create the NetCDF-4 file `path` through a temporary renamed at the end (so a failure never
/// leaves a half-written file under that name), without fill values, and let `body` define
/// and write it.
void writeNetcdf4Atomically(const std::filesystem::path& path,
                            const std::function<void(NetcdfFile&)>& body);

/// Read and check the header of the root group `root`: ParseError unless strata_format is
/// `format.name` (UnsupportedError for another version), ParseError or ValueError naming the
/// file for a bad grid, z_base, material table or voxel source. `checkSizes` runs once the
/// grid is known, before the material table is read: the format bounds its own arrays by the
/// file size first, so a forged size is reported as such whatever else the file lacks.
Header readHeader(const NcGroupReader& root, const FileFormat& format,
                  const std::function<void(const Grid2D&)>& checkSizes = {});

/// The variable cell_flags of `root` if there is one (ParseError unless ubyte cell_flags(cell)).
std::optional<int> findCellFlags(const NcGroupReader& root);

/// True if `path` is a NetCDF file whose strata_format is `formatName` (never throws).
bool hasFormat(const std::filesystem::path& path, const char* formatName);

} // namespace strata::io::stacknc
