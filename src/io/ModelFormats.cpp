// The format table and choosing a format from a name, an extension or the file's content.

#include "strata/io/ModelFormats.hpp"

#include "strata/io/borehole/LayerModel.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "common/ClassicHeader.hpp"

#include <algorithm>
#include <cctype>

namespace strata::io {

namespace {
std::string lowerExtension(const std::filesystem::path& p) {
    auto e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
}

bool isNetcdfExtension(const std::string& e) { return e == ".nc" || e == ".nc4"; }

// The QuadStack naming convention: NAME.qs.nc (or .qs.nc4).
bool isQuadStackName(const std::filesystem::path& p) {
    auto stem = p.stem().extension().string();
    std::transform(stem.begin(), stem.end(), stem.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return stem == ".qs";
}

// The first format of the table that lists the extension (table order settles .xml: GML).
ModelFormat fromExtension(const std::filesystem::path& path) {
    auto e = lowerExtension(path);
    for (const auto& f : modelFormats())
        if (std::find(f.extensions.begin(), f.extensions.end(), e) != f.extensions.end())
            return f.format;
    // A spreadsheet is the usual near miss for borehole logs.
    if (e == ".xlsx" || e == ".xls" || e == ".ods")
        throw UnsupportedError(path.string() + ": a spreadsheet workbook is not read; save the "
                               "sheet as CSV (UTF-8) and give that file");
    // Every extension of the table once, with the formats that use it.
    std::vector<std::pair<std::string, std::string>> uses; // extension, "name, name"
    for (const auto& f : modelFormats())
        for (const auto& x : f.extensions) {
            auto it = std::find_if(uses.begin(), uses.end(),
                                   [&](const auto& u) { return u.first == x; });
            const std::string name =
                std::string(f.name) + (!f.canRead ? " output" : !f.canWrite ? " input" : "");
            if (it == uses.end())
                uses.push_back({x, name});
            else
                it->second += ", " + name;
        }
    std::string list;
    for (const auto& [x, names] : uses) list += (list.empty() ? "" : "; ") + x + " (" + names + ")";
    throw UnsupportedError(path.string() + ": cannot tell the format from the extension '" + e +
                           "'; known: " + list + "; or give --format");
}
} // namespace

const std::vector<ModelFormatInfo>& modelFormats() {
    static const std::vector<ModelFormatInfo> table = {
        {ModelFormat::StackNetcdf,
         "stacks",
         {".nc", ".nc4"},
         "SBRT stacks as NetCDF-4/CF ragged arrays",
         true,
         true,
         false},
        {ModelFormat::VoxelNetcdf,
         "voxels",
         {".nc", ".nc4"},
         "dense CF voxel NetCDF (GeoTOP style)",
         true,
         true,
         false},
        {ModelFormat::RawVoxels,
         "raw",
         {".json", ".raw"},
         "raw voxel labels with a JSON sidecar",
         true,
         true,
         false},
        {ModelFormat::Vtu,
         "vtu",
         {".vtu"},
         "VTK XML unstructured grid of hexahedra, for ParaView",
         false,
         true,
         false},
        {ModelFormat::Gml,
         "gml",
         {".gml", ".xml"},
         "SBRT-GML: OGC CIS 1.1 coverage with the Strata ADE",
         true,
         true,
         false},
        {ModelFormat::Boreholes,
         "boreholes",
         {".csv", ".ags", ".txt", ".xml"},
         "borehole logs (CSV, AGS 4.0 / 3.1, BRO XML): a layer-cake model is interpolated",
         true,
         false,
         true},
        {ModelFormat::LayerModel,
         "layers",
         {".nc", ".nc4"},
         "layer model: per-unit top/bottom grids in NetCDF (REGIS, nlmod)",
         true,
         false,
         false},
        {ModelFormat::QuadStack,
         "quadstack",
         {".nc", ".nc4"},
         "QuadStack: quadtree-compressed stacks in NetCDF-4 groups (.qs.nc by convention)",
         true,
         true,
         false},
    };
    return table;
}

const ModelFormatInfo& modelFormatInfo(ModelFormat format) {
    for (const auto& f : modelFormats())
        if (f.format == format)
            return f;
    throw ValueError("unknown model format " + std::to_string(int(format)));
}

const char* modelFormatName(ModelFormat format) { return modelFormatInfo(format).name; }

std::vector<std::string> modelFormatNames() {
    std::vector<std::string> names;
    for (const auto& f : modelFormats())
        names.emplace_back(f.name);
    return names;
}

ModelFormat parseModelFormat(const std::string& name) {
    std::string list;
    for (const auto& f : modelFormats()) {
        if (name == f.name)
            return f.format;
        list += (list.empty() ? "" : ", ") + std::string(f.name);
    }
    throw ValueError("--format '" + name + "' is not one of " + list);
}

std::string modelFormatsHelp() {
    std::size_t nameWidth = 0, extWidth = 0;
    std::vector<std::string> exts;
    for (const auto& f : modelFormats()) {
        std::string e;
        for (const auto& x : f.extensions)
            e += (e.empty() ? "" : " ") + x;
        exts.push_back(e);
        nameWidth = std::max(nameWidth, std::string(f.name).size());
        extWidth = std::max(extWidth, e.size());
    }
    std::string text;
    for (std::size_t k = 0; k < modelFormats().size(); ++k) {
        const auto& f = modelFormats()[k];
        std::string name = f.name;
        const char* use = f.canRead && f.canWrite ? "in, out" : f.canRead ? "in" : "out";
        text += "  " + name + std::string(nameWidth - name.size() + 2, ' ') + exts[k] +
                std::string(extWidth - exts[k].size() + 2, ' ') + f.description + " (" + use +
                ")\n";
    }
    return text;
}

namespace {
// A classic (CDF) header that Strata's own walk finds damaged: libnetcdf's parser would
// allocate whatever it declares, so the voxel reader reports it instead.
bool damagedClassicHeader(const std::filesystem::path& path) {
    return detail::inspectClassicHeader(path).status == detail::ClassicHeader::Status::Invalid;
}
} // namespace

ModelFormat detectReadFormat(const std::filesystem::path& path,
                             const std::optional<std::string>& format) {
    const auto e = lowerExtension(path);
    auto f = format                 ? parseModelFormat(*format)
             : isNetcdfExtension(e) ? (damagedClassicHeader(path) ? ModelFormat::VoxelNetcdf
                                       : isStackNetcdf(path)      ? ModelFormat::StackNetcdf
                                       : isQuadStackNetcdf(path)  ? ModelFormat::QuadStack
                                       : isLayerModelNetcdf(path) ? ModelFormat::LayerModel
                                                                  : ModelFormat::VoxelNetcdf)
                                    : fromExtension(path);
    if (!modelFormatInfo(f).canRead)
        throw UnsupportedError(path.string() + ": VTK files are an export format; strata "
                                               "writes them but does not read them");
    // A .xml input that is not SBRT-GML is a BRO XML borehole delivery (BHR-GT, BHR-G, BHR-P).
    if (!format && f == ModelFormat::Gml && e == ".xml" && !isSbrtGml(path))
        return ModelFormat::Boreholes;
    return f;
}

ModelFormat detectWriteFormat(const std::filesystem::path& path,
                              const std::optional<std::string>& format,
                              std::optional<ModelFormat> input) {
    auto f = format ? parseModelFormat(*format)
             : isNetcdfExtension(lowerExtension(path))
                 ? (isQuadStackName(path)              ? ModelFormat::QuadStack
                    : input == ModelFormat::StackNetcdf ? ModelFormat::VoxelNetcdf
                                                        : ModelFormat::StackNetcdf)
                 : fromExtension(path);
    if (!modelFormatInfo(f).canWrite)
        throw UnsupportedError(path.string() + ": " + modelFormatName(f) +
                               " files are inputs only; write stacks (.nc), .gml or voxels");
    return f;
}

} // namespace strata::io
