// The voxel oracle of samples/calc/subset.sma: its section, slice, clipped block and horizon
// maps against looking up the same points in the dense volume of the bundled sample.

#include "CliTestUtil.hpp"
#include "PngRaster.hpp"
#include "SampleVoxels.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/io/image/MaterialPng.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/raster/Raster.hpp"
#include "strata/util/CsvReader.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <set>

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {

// The script's path and box (samples/calc/subset.sma).
constexpr double kFromX = 98050, kFromY = 486050, kToX = 105950, kToY = 491950;
constexpr double kSliceZ = -5;
constexpr double kBoxMin[3] = {100000, 487000, -30}, kBoxMax[3] = {103000, 490000, 5};

// The script's outputs and the oracle's input, shared by the checks below: one run of the
// script serves them all (ctest runs every test in a process of its own, so one test).
std::unique_ptr<TempDir> dir;
std::unique_ptr<SampleVoxels> voxels;
std::map<std::string, Rgb> colours; // display colour of each material name

void runScript() {
    dir = std::make_unique<TempDir>("calc-subset-oracle");
    auto r = runCommand("cd " + q(sourceDir()) + " && " + shellQuote(STRATA_EXE) +
                        " calc samples/calc/subset.sma -q --set out=" + q(dir->path()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    voxels = std::make_unique<SampleVoxels>(sampleVoxels());
    // The colours the images use: the table the script's load() makes.
    io::ModelReadOptions o;
    o.voxel.legendCsv = sourceDir() / "samples/geotop_lithoklasse.csv";
    const auto model = io::readModel(sourceDir() / "samples/geotop_sample.nc", o);
    for (std::size_t id = 0; id < model.materials().size(); ++id)
        colours[id == 0 ? "unknown" : model.materials().at(MaterialId(id)).name] =
            io::materialDisplayColour(model.materials(), MaterialId(id));
}
Rgb colour(const std::string& name) { return colours.at(name); }

// One row of section.csv.
struct SectionSample {
    double distance, x, y, z;
    std::string name;
};

std::vector<SectionSample> readSectionCsv(const std::filesystem::path& path) {
    CsvReader csv(path);
    CsvRecord rec;
    EXPECT_TRUE(csv.next(rec)); // header
    std::vector<SectionSample> out;
    while (csv.next(rec))
        out.push_back({std::stod(rec.fields.at(0)), std::stod(rec.fields.at(1)),
                       std::stod(rec.fields.at(2)), std::stod(rec.fields.at(3)),
                       rec.fields.at(5)});
    return out;
}

// Sorted distinct values of a member of the section samples.
std::vector<double> distinct(const std::vector<SectionSample>& s, double SectionSample::*m) {
    std::set<double> v;
    for (const auto& x : s) v.insert(x.*m);
    return {v.begin(), v.end()};
}

// Every sample of the section sits on the path at its column's centre distance, at a row-centre
// height, and holds the material of the voxel there; the columns' voxels above the top row
// are all unknown, so the section leaves out nothing.
void sectionCsvMatchesVoxelLookupsAlongThePath() {
    const auto samples = readSectionCsv(dir->path() / "section.csv");
    const auto ds = distinct(samples, &SectionSample::distance);
    const auto zs = distinct(samples, &SectionSample::z);
    ASSERT_EQ(samples.size(), ds.size() * zs.size()); // a full grid of samples
    const double length = std::hypot(kToX - kFromX, kToY - kFromY);
    const double dz = zs[1] - zs[0];
    const auto& g = voxels->v.geometry;
    EXPECT_NEAR(zs.front(), g.zBase + 0.5 * dz, 1e-9);
    for (std::size_t r = 0; r < zs.size(); ++r)
        EXPECT_NEAR(zs[r], zs[0] + double(r) * dz, 1e-6);
    for (std::size_t c = 0; c < ds.size(); ++c)
        EXPECT_NEAR(ds[c], (double(c) + 0.5) * length / double(ds.size()), 1e-6);
    std::uint64_t known = 0;
    for (const auto& s : samples) {
        const double t = s.distance / length;
        ASSERT_NEAR(s.x, kFromX + t * (kToX - kFromX), 1e-6);
        ASSERT_NEAR(s.y, kFromY + t * (kToY - kFromY), 1e-6);
        ASSERT_EQ(s.name, voxels->nameAt({s.x, s.y, s.z}))
            << "at distance " << s.distance << ", height " << s.z;
        known += s.name != "unknown";
    }
    EXPECT_GT(known, samples.size() / 4);
    const double top = zs.back() + 0.5 * dz;
    for (double d : ds) {
        const double t = d / length;
        const auto cell = g.grid.cellAt(kFromX + t * (kToX - kFromX), kFromY + t * (kToY - kFromY));
        ASSERT_TRUE(cell);
        for (std::uint32_t k = 0; k < g.nz; ++k)
            if (voxels->centre(cell->i, cell->j, k).z > top) {
                ASSERT_EQ(voxels->name(cell->i, cell->j, k), "unknown") << "above the section";
            }
    }
}

// The section image: each pixel of the raster shows the colour of the voxel at its column's
// path point and its row's height.
void sectionPngShowsTheVoxelsAlongThePath() {
    const auto samples = readSectionCsv(dir->path() / "section.csv");
    const auto ds = distinct(samples, &SectionSample::distance);
    const auto zs = distinct(samples, &SectionSample::z);
    const auto png = readFramedPng(dir->path() / "section.png");
    const double length = std::hypot(kToX - kFromX, kToY - kFromY);
    const auto nx = std::uint32_t(ds.size()), ny = std::uint32_t(zs.size());
    EXPECT_EQ(png.width % nx, 0) << "whole pixels per column";
    EXPECT_GE(std::max(png.width, png.height), 800) << "enlarged to a readable size";
    EXPECT_EQ(wrongPixels(png, nx, ny,
                          [&](std::uint32_t i, std::uint32_t j) {
                              const double t = ds[i] / length;
                              return colour(voxels->nameAt({kFromX + t * (kToX - kFromX),
                                                            kFromY + t * (kToY - kFromY), zs[j]}));
                          }),
              0u);
}

// The slice image: each pixel shows the voxel at its cell's centre and the slice height (a
// height on a voxel boundary takes the voxel below, as intervals span (base, top]).
void slicePngShowsTheVoxelsAtTheHeight() {
    const auto png = readFramedPng(dir->path() / "slice_minus5.png");
    const auto& g = voxels->v.geometry.grid;
    // 80 x 60 cells enlarged to 800 pixels on the longer side: 10 x 10 pixels a cell.
    EXPECT_EQ(png.width, 800);
    EXPECT_EQ(png.height, 600);
    std::set<std::string> seen;
    EXPECT_EQ(wrongPixels(png, g.nx, g.ny,
                          [&](std::uint32_t i, std::uint32_t j) {
                              const auto n = voxels->nameAt({g.centreX(i), g.centreY(j), kSliceZ});
                              seen.insert(n);
                              return colour(n);
                          }),
              0u);
    EXPECT_GE(seen.size(), 3u); // a slice through several materials
}

// The clipped block: the cells whose centres are in the box, and there every voxel centre
// inside the box's heights keeps its material while those outside are unknown.
void clippedBlockHoldsTheVoxelsInsideTheBox() {
    const auto block = io::readStackNetcdf(dir->path() / "block.nc");
    const auto& g = voxels->v.geometry;
    const auto nameOf = [&](const Point3& p) {
        return block.materials().at(block.sample(p)).name;
    };
    std::uint32_t cellsX = 0, cellsY = 0;
    std::uint64_t inside = 0;
    for (std::uint32_t j = 0; j < g.grid.ny; ++j)
        for (std::uint32_t i = 0; i < g.grid.nx; ++i) {
            const double cx = g.grid.centreX(i), cy = g.grid.centreY(j);
            const bool inX = cx >= kBoxMin[0] && cx <= kBoxMax[0];
            const bool inY = cy >= kBoxMin[1] && cy <= kBoxMax[1];
            cellsX += j == 0 && inX;
            cellsY += i == 0 && inY;
            for (std::uint32_t k = 0; k < g.nz; ++k) {
                const auto p = voxels->centre(i, j, k);
                const bool in = inX && inY && p.z > kBoxMin[2] && p.z <= kBoxMax[2];
                const std::string want = in ? voxels->name(i, j, k) : "unknown";
                ASSERT_EQ(nameOf(p), want) << "voxel (" << i << ", " << j << ", " << k << ")";
                inside += in && want != "unknown";
            }
        }
    EXPECT_EQ(block.grid().nx, cellsX);
    EXPECT_EQ(block.grid().ny, cellsY);
    EXPECT_EQ(block.grid().dx, g.grid.dx);
    EXPECT_GT(inside, 0u);
}

// Per cell of the sample: the highest top and lowest base of the voxels of `names`, and their
// total thickness (NaN where the column has none), metres.
struct ColumnHorizons {
    std::vector<double> top, base, thickness;
};
ColumnHorizons columnHorizons(const SampleVoxels& sv, const std::set<std::string>& names) {
    const auto& g = sv.v.geometry;
    const auto cells = g.grid.cellCount();
    const double nan = std::nan("");
    ColumnHorizons h{std::vector<double>(cells, nan), std::vector<double>(cells, nan),
                     std::vector<double>(cells, nan)};
    for (std::uint32_t j = 0; j < g.grid.ny; ++j)
        for (std::uint32_t i = 0; i < g.grid.nx; ++i)
            for (std::uint32_t k = 0; k < g.nz; ++k) {
                if (!names.count(sv.name(i, j, k))) continue;
                const auto c = i + std::size_t(g.grid.nx) * j;
                const double base = g.zBase + double(k) * g.dz;
                if (std::isnan(h.base[c])) h.base[c] = base, h.thickness[c] = 0.0;
                h.top[c] = base + g.dz;
                h.thickness[c] += g.dz;
            }
    return h;
}

// Equal, or both NaN; within float precision of heights stored relative to z_base.
bool sameValue(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= 1e-4;
}

// The horizon maps (GeoTIFF and CSV) against the voxel columns.
void horizonMapsMatchTheVoxelColumns() {
    const auto& g = voxels->v.geometry.grid;
    const auto klei = columnHorizons(*voxels, {"klei"});
    const auto sand = columnHorizons(*voxels, {"zand fijn", "zand midden", "zand grof"});
    const auto top = io::readRaster(dir->path() / "klei_top.tif");
    const auto thick = io::readRaster(dir->path() / "sand_thickness.tif");
    for (const auto* r : {&top, &thick}) {
        ASSERT_EQ(r->grid.nx, g.nx);
        ASSERT_EQ(r->grid.ny, g.ny);
        EXPECT_DOUBLE_EQ(r->grid.x0, g.x0);
        EXPECT_DOUBLE_EQ(r->grid.y0, g.y0);
    }
    std::uint64_t withKlei = 0;
    for (std::uint32_t j = 0; j < g.ny; ++j)
        for (std::uint32_t i = 0; i < g.nx; ++i) {
            const auto c = i + std::size_t(g.nx) * j;
            ASSERT_TRUE(sameValue(top.at(i, j), klei.top[c]))
                << "klei top of cell (" << i << ", " << j << "): " << top.at(i, j) << " vs "
                << klei.top[c];
            ASSERT_TRUE(sameValue(thick.at(i, j), sand.thickness[c]))
                << "sand thickness of cell (" << i << ", " << j << "): " << thick.at(i, j)
                << " vs " << sand.thickness[c];
            withKlei += !std::isnan(klei.top[c]);
        }
    EXPECT_GT(withKlei, 0u);
    // klei_base.csv: x, y of the cell centre, then the base (empty or nan where none).
    CsvReader csv(dir->path() / "klei_base.csv");
    CsvRecord rec;
    ASSERT_TRUE(csv.next(rec));
    std::uint64_t rows = 0;
    while (csv.next(rec)) {
        const auto cell = g.cellAt(std::stod(rec.fields.at(0)), std::stod(rec.fields.at(1)));
        ASSERT_TRUE(cell);
        const auto& v = rec.fields.at(2);
        const double value = v.empty() ? std::nan("") : std::stod(v);
        ASSERT_TRUE(sameValue(value, klei.base[cell->i + std::size_t(g.nx) * cell->j]))
            << "klei base at line " << rec.line << ": " << v;
        ++rows;
    }
    EXPECT_EQ(rows, g.cellCount());
}

} // namespace

TEST(CliCalcTest, subsetSampleScriptMatchesTheVoxelOracle) {
    runScript();
    ASSERT_FALSE(HasFatalFailure());
    {
        SCOPED_TRACE("sectionCsvMatchesVoxelLookupsAlongThePath");
        sectionCsvMatchesVoxelLookupsAlongThePath();
    }
    {
        SCOPED_TRACE("sectionPngShowsTheVoxelsAlongThePath");
        sectionPngShowsTheVoxelsAlongThePath();
    }
    {
        SCOPED_TRACE("slicePngShowsTheVoxelsAtTheHeight");
        slicePngShowsTheVoxelsAtTheHeight();
    }
    {
        SCOPED_TRACE("clippedBlockHoldsTheVoxelsInsideTheBox");
        clippedBlockHoldsTheVoxelsInsideTheBox();
    }
    {
        SCOPED_TRACE("horizonMapsMatchTheVoxelColumns");
        horizonMapsMatchTheVoxelColumns();
    }
    dir.reset();
}
