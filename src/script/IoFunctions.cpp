// load and save: models through io's format table, the other values by type and extension.

#include "Builtins.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/io/field/MaterialRasterWrite.hpp"
#include "strata/io/field/PointFieldWrite.hpp"
#include "strata/io/field/ScalarRasterWrite.hpp"
#include "strata/io/field/ZoneTableWrite.hpp"
#include "strata/io/image/MaterialPng.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/raster/GeoTiffWriter.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <filesystem>

namespace strata::script::detail {

namespace fs = std::filesystem;

namespace {

std::string extensionOf(const fs::path& p) { return asciiLower(p.extension().string()); }

/// Run `read` of the input `path` under the running script's read scope (the CLI's crash
/// guard), or as is when it has none.
void readingFile(const CallArgs& a, const fs::path& path, const std::function<void()>& read) {
    if (a.context().readScope)
        a.context().readScope(path, read);
    else
        read();
}

Value loadImpl(const CallArgs& a) {
    fs::path path = a["path"].asString();
    if (!fs::exists(path))
        a.fail("path", path.string() + ": no such file");
    io::ModelReadOptions o;
    if (a.given("format")) {
        try {
            o.format = io::parseModelFormat(a["format"].asString());
        } catch (const ValueError& e) {
            a.fail("format", e.what());
        }
    }
    if (a.given("var"))
        o.voxel.variable = a["var"].asString();
    if (a.given("legend")) {
        fs::path legend = a["legend"].asString();
        if (!fs::exists(legend))
            a.fail("legend", legend.string() + ": no such file");
        o.voxel.legendCsv = legend;
        o.legendCsvs.push_back(legend);
    }
    o.voxel.coords = choiceArg(a, "coords", {"centre", "corner"}) == "centre"
                         ? io::CoordinateMode::Centre
                         : io::CoordinateMode::Corner;
    o.threads = a.context().threads;
    o.progress = a.context().progress;
    // Detecting the format already decodes a NetCDF file's metadata: both under the scope.
    io::ModelFormat format{};
    readingFile(a, path, [&] { format = o.format ? *o.format : io::detectReadFormat(path); });
    if (format == io::ModelFormat::Boreholes)
        a.fail("path", path.string() +
                           " holds borehole logs; load reads models: build one "
                           "first with strata convert " +
                           path.string() + " model.nc");
    o.format = format;
    StackGrid grid;
    readingFile(a, path, [&] { grid = io::readModel(path, o); });
    return Value::stacks(std::move(grid));
}

[[noreturn]] void badExtension(const CallArgs& a, const Value& v, const std::string& accepted) {
    a.fail("path", "a value of type " + std::string(typeName(v.type())) + " is saved as " +
                       accepted + "; the path '" + a["path"].asString() +
                       "' has none of these extensions");
}

void saveModel(const CallArgs& a, const StackGrid& grid, const fs::path& path) {
    io::ModelWriteOptions o;
    try {
        o.format = io::detectWriteFormat(
            path, a.given("format") ? std::optional(a["format"].asString()) : std::nullopt);
    } catch (const Error& e) {
        a.fail(a.given("format") ? "format" : "path", e.what());
    }
    if (a.given("dz"))
        o.dzM = finiteArg(a, "dz", true);
    o.progress = a.context().progress;
    io::writeModel(grid, path, o);
}

void saveImage(const CallArgs& a, const field::MaterialRaster& image, const fs::path& path) {
    auto ext = extensionOf(path);
    if (ext == ".png") {
        io::MaterialPngOptions o;
        // Not given: the writer's automatic scale (at least 800 pixels on the longer side).
        if (a.given("scale"))
            o.pixelScale = std::uint32_t(integerArg(a, "scale", 1, 256));
        o.verticalExaggeration = finiteArg(a, "exaggeration", true);
        o.legend = a["legend"].asBool();
        io::writeMaterialPng(image, path, o);
    } else if (ext == ".csv") {
        io::writeMaterialRasterCsv(image, path);
    } else if (ext == ".nc") {
        io::writeMaterialRasterNetcdf(image, path);
    } else {
        badExtension(a, a["value"], ".png, .csv or .nc");
    }
}

void saveRaster(const CallArgs& a, const field::ScalarRaster& raster, const fs::path& path) {
    auto ext = extensionOf(path);
    if (ext == ".tif" || ext == ".tiff")
        io::writeGeoTiff(raster, path);
    else if (ext == ".csv")
        io::writeScalarRasterCsv(raster, path);
    else if (ext == ".nc")
        io::writeScalarRasterNetcdf(raster, path);
    else
        badExtension(a, a["value"], ".tif, .csv or .nc");
}

Value saveImpl(const CallArgs& a) {
    const Value& v = a["value"];
    fs::path path = a["path"].asString();
    if (path.empty())
        a.fail("path", "the path is empty");
    // An output folder named on the command line (--set out=results) need not exist yet.
    std::error_code ec;
    if (path.has_parent_path())
        fs::create_directories(path.parent_path(), ec);
    if (ec)
        a.fail("path", path.parent_path().string() + ": cannot create the folder: " + ec.message());
    auto ext = extensionOf(path);
    switch (v.type()) {
    case Type::Stacks:
        saveModel(a, v.asStacks(), path);
        break;
    case Type::Image:
        saveImage(a, v.asImage(), path);
        break;
    case Type::Raster:
        saveRaster(a, v.asRaster(), path);
        break;
    case Type::Points:
        if (ext == ".csv")
            io::writePointFieldCsv(v.asPoints(), path);
        else if (ext == ".nc")
            io::writePointFieldNetcdf(v.asPoints(), path);
        else
            badExtension(a, v, ".csv or .nc");
        break;
    case Type::Zones:
        if (ext == ".csv")
            io::writeZoneTableCsv(v.asZones().table, path);
        else if (ext == ".nc")
            io::writeStackNetcdf(v.asZones().stacks, path);
        else
            badExtension(a, v, ".csv (the table) or .nc (the zone stacks with percent)");
        break;
    default:
        a.fail("value", "save writes models, images, rasters, points and zones, not a " +
                            std::string(typeName(v.type())));
    }
    return Value();
}

} // namespace

void addIoFunctions(FunctionRegistry& r) {
    r.add(declare(
        "load", "files",
        {param("path", kStringT, "the model file: any format strata convert reads"),
         option("var", kStringT, Value(), "the only integer 3-D variable",
                "voxel NetCDF: the categorical variable"),
         option("legend", kStringT, Value(), "none",
                "CSV code,name[,r,g,b] naming the materials (voxels) or units (layer model)"),
         option("format", kStringT, Value(), "from the extension and content",
                "a --format name of strata convert"),
         option("coords", kStringT, Value::string("centre"), "\"centre\"",
                "voxel NetCDF: coordinates give cell centres or corners")},
        kStacksT, "Read a model: stacks, voxels (GeoTOP NetCDF, raw), SBRT-GML, layer models.",
        "s = load(\"model.nc\", var = \"strat\", legend = \"units.csv\")", loadImpl));
    r.add(declare(
        "save", "files",
        {param("value", kStacksT | kImageT | kRasterT | kPointsT | kZonesT, "what to write"),
         param("path", kStringT,
               "output file; the extension picks the writer: models as strata convert; "
               "image .png/.csv/.nc; raster .tif/.csv/.nc; points .csv/.nc; zones .csv "
               "(table) or .nc (stacks)"),
         option("format", kStringT, Value(), "from the extension",
                "models: a --format name of strata convert"),
         option("dz", kNumberT, Value(), "the source voxel height",
                "models as voxels: voxel height, metres"),
         option("scale", kNumberT, Value(), "auto",
                "png: pixels per raster column; auto = the smallest whole number giving the "
                "raster at least 800 pixels on its longer side"),
         option("exaggeration", kNumberT, Value::number(1), "1",
                "png sections: vertical exaggeration"),
         option("legend", kBoolT, Value::boolean(true), "true",
                "png: title, axes and legend around the image")},
        kNothingT, "Write a value to a file (folders are created; the file appears only complete).",
        "save(sand, out + \"/sand.nc\")", saveImpl));
}

} // namespace strata::script::detail
