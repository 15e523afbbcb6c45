#pragma once
/// @file ModelFormats.hpp
/// @brief The one table of model file formats (name, extensions, description, detection,
/// read, write) that `strata convert`, `info`, `sample`, `calc`'s load/save and `--help` all
/// use, so the CLI and the script layer read and write the same files the same way.
///
/// Borehole logs are a table entry that readModel does not read: turning logs into stacks
/// is the layer-cake builder of the model layer, which io may not use, so the caller
/// (tools/strata/BoreholeModel.cpp) does it. Layer models (per-unit NetCDF grids) are read
/// here.

#include "strata/core/StackGrid.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Progress.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

/// The model file formats.
enum class ModelFormat : std::uint8_t {
    StackNetcdf, ///< SBRT stacks, NetCDF-4/CF ragged arrays ("stacks")
    VoxelNetcdf, ///< dense CF voxel NetCDF, GeoTOP style ("voxels")
    RawVoxels,   ///< raw labels + JSON sidecar ("raw")
    Vtu,         ///< VTK XML unstructured grid of hexahedra, output only ("vtu")
    Gml,         ///< SBRT-GML, an OGC CIS 1.1 coverage with the Strata ADE ("gml")
    Boreholes,   ///< borehole logs, CSV, AGS 4.0 / 3.1 or BRO XML, input only ("boreholes")
    LayerModel,  ///< per-unit top/bottom grids in NetCDF (REGIS, nlmod), input only ("layers")
    QuadStack,   ///< QuadStack: quadtree-compressed stacks in NetCDF-4 groups ("quadstack")
};

/// One row of the format table.
struct ModelFormatInfo {
    ModelFormat format;                  ///< the format
    const char* name;                    ///< as --format spells it, e.g. "stacks"
    std::vector<std::string> extensions; ///< lower-case file extensions with the dot, e.g. ".nc"
    const char* description;             ///< one line for --help
    bool canRead;      ///< a model can be read from it (by readModel or the caller)
    bool canWrite;     ///< writeModel writes it
    bool readByCaller; ///< readable, but needs the model layer (boreholes)
};

/// Every format, in the order --help lists them.
const std::vector<ModelFormatInfo>& modelFormats();
/// The table row of a format.
const ModelFormatInfo& modelFormatInfo(ModelFormat format);
/// The --format name of a format, e.g. "stacks".
const char* modelFormatName(ModelFormat format);
/// Every --format name, in table order (for option validators).
std::vector<std::string> modelFormatNames();
/// Parse a --format name (throws ValueError listing the accepted names).
ModelFormat parseModelFormat(const std::string& name);
/// The formats as --help lines, one per format: "  name  .ext, .ext  description [in/out]".
std::string modelFormatsHelp();

/// Format of an existing input file: `format` (a --format name) if given, else the
/// extension and, for .nc/.nc4, the content (the strata_format attribute: "sbrt-stacks" or
/// "quadstack", then the layer-model variables, else voxels); a .xml file that is not SBRT-GML is a BRO
/// borehole delivery. Throws ValueError (unknown name) or UnsupportedError (unknown
/// extension, or an output-only format).
ModelFormat detectReadFormat(const std::filesystem::path& path,
                             const std::optional<std::string>& format = {});
/// Format of an output file: `format` if given, else the extension; a name ending in .qs.nc is
/// a QuadStack, another .nc output a stack file unless `input` is a stack file (then voxels:
/// stacks to stacks would be a copy).
/// Throws ValueError (unknown name) or UnsupportedError (unknown extension, input-only format).
ModelFormat detectWriteFormat(const std::filesystem::path& path,
                              const std::optional<std::string>& format = {},
                              std::optional<ModelFormat> input = {});

/// How readModel reads a file.
struct ModelReadOptions {
    std::optional<ModelFormat> format;             ///< default: detectReadFormat(path)
    VoxelNetcdfReadOptions voxel;                  ///< voxel NetCDF: variable, coordinates, legend
    std::vector<std::filesystem::path> legendCsvs; ///< layer model: unit legend CSVs
    unsigned threads = 0;                          ///< voxel encoding threads, 0 = all cores
    ProgressFn progress;                           ///< progress callback
};

/// Read a model file of any readable format as stacks (validated). Throws UnsupportedError
/// for borehole logs (the caller builds those) and output-only formats, else what the
/// format's reader throws (IoError, ParseError, ValueError naming the file).
StackGrid readModel(const std::filesystem::path& path, const ModelReadOptions& options = {});

/// How writeModel writes a file.
struct ModelWriteOptions {
    std::optional<ModelFormat> format;              ///< default: detectWriteFormat(path)
    int deflateLevel = 4;                           ///< NetCDF zlib level 0-9, 0 = uncompressed
    std::string voxelVariable = "lithok";           ///< voxel NetCDF: name of the label variable
    std::optional<double> dzM;                      ///< voxel outputs: voxel height, metres, when
                                                    ///< the grid does not come from voxels
    GmlEncoding gmlEncoding = GmlEncoding::Compact; ///< GML: standard or compact
    std::uint32_t gmlTileSize = 64;                 ///< compact GML: cells per tile side, 1-4096
    bool gmlKeepAllMaterials = false;               ///< GML: every material, not only those used
    std::uint32_t quadstackBlock = 8;               ///< QuadStack: heightfield block side, values
    double quadstackQuantumM = 0.0;                 ///< QuadStack: height quantum, metres (0: lossless)
    ProgressFn progress;                            ///< progress callback
};

/// Write a grid as stack NetCDF, voxel NetCDF, raw voxels, SBRT-GML, VTU or QuadStack, atomically (a
/// failure leaves any existing file untouched). Throws UnsupportedError for input-only
/// formats, ValueError (voxels without a known height, bad options) or IoError.
void writeModel(const StackGrid& grid, const std::filesystem::path& path,
                const ModelWriteOptions& options = {});

} // namespace strata::io
