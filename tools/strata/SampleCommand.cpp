// strata sample FILE --points PTS.csv [--out OUT.csv]: f_m at points.

#include "ColumnsOption.hpp"
#include "Command.hpp"
#include "ModelInput.hpp"
#include "PointsCsv.hpp"

#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <fstream>
#include <optional>
#include <ostream>

namespace strata::cli {

namespace {
struct SampleArgs {
    ModelInputArgs model;
    std::string points;
    ColumnMap columns; // x, y, z column names of the points file
    std::optional<std::string> output;
};

// Model: a StackGrid or a QuadStack (sampled as it is, never expanded to stacks).
template <class Model>
void samplePoints(const Model& grid, PointsCsvReader& reader, std::ostream& out) {
    out << "x,y,z,code,material\n";
    std::vector<CsvPoint> batch;
    std::vector<Point3> pts;
    std::vector<MaterialId> ids;
    constexpr std::size_t kBatch = 1 << 16;
    while (reader.next(batch, kBatch)) {
        pts.resize(batch.size());
        ids.resize(batch.size());
        for (std::size_t k = 0; k < batch.size(); ++k) pts[k] = batch[k].p;
        grid.sample(pts, ids);
        for (std::size_t k = 0; k < batch.size(); ++k) {
            const auto& m = grid.materials().at(ids[k]);
            // Unknown (outside the model or no data) reads "unknown" in both columns.
            const std::string code = ids[k] == kUnknownMaterial ? "unknown" : m.code;
            const std::string name = ids[k] == kUnknownMaterial ? "unknown" : m.name;
            out << batch[k].xyzText << ',' << csvField(code) << ',' << csvField(name) << '\n';
        }
    }
}
} // namespace

Runner declareSample(CLI::App& app) {
    auto a = std::make_shared<SampleArgs>();
    app.footer("Sample the material f_m(x, y, z) at points. The points CSV has a header "
               "naming columns x, y, z, or the columns --columns names (x, y in the model's SRS "
               "units, z in metres of its vertical datum); ',', ';' (then decimal commas) or "
               "tab separated. The output repeats x,y,z and adds code (the material's code in "
               "the source data) and material (its name); both read 'unknown' outside the "
               "model.");
    declareModelInput(app, a->model);
    app.add_option("--points", a->points, "CSV of points with header x,y,z")->required()
        ->check(CLI::ExistingFile);
    addColumnsOption(app, a->columns, {"x", "y", "z"},
                     "names of the points file's x, y, z columns (default x, y, z), e.g. "
                     "--columns x=E,y=N,z=depth");
    app.add_option("--out", a->output, "output CSV (default: standard output)");
    return [a](const Streams& s) {
        std::optional<quadstack::QuadStack> qs;
        StackGrid grid;
        if (detectInputFormat(a->model.input, a->model.inputFormat) == FileFormat::QuadStack) {
            ReadCrashGuard guard(a->model.input);
            qs = io::readQuadStackNetcdf(a->model.input);
        } else {
            FileFormat format;
            grid = loadModelInput(a->model, s, format);
        }
        PointsCsvReader reader(a->points, a->columns);
        const auto sampleTo = [&](std::ostream& out) {
            if (qs) samplePoints(*qs, reader, out);
            else samplePoints(grid, reader, out);
        };
        if (!a->output) {
            sampleTo(s.out);
            return 0;
        }
        AtomicFile file(*a->output);
        {
            std::ofstream out(file.tempPath());
            sampleTo(out);
            out.flush();
            if (!out) throw IoError(*a->output + ": write error");
        }
        file.commit();
        return 0;
    };
}

} // namespace strata::cli
