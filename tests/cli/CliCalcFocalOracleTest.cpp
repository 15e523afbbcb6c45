// The voxel oracle of samples/calc/focal.sma: the klei normals against the faces and a Moore
// kernel evaluated in the sample's dense volume, and the flooded model against the voxel
// columns (ground kept, water volume conserved, every water surface at balance).

#include "CliTestUtil.hpp"
#include "SampleVoxels.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/raster/Raster.hpp"
#include "strata/util/CsvReader.hpp"

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {

// The script's flood: rain depth and tolerance, metres (samples/calc/focal.sma).
constexpr double kRain = 0.5, kTolerance = 0.001;

// The script's outputs and the oracle's input, shared by the checks below: one run of the
// script serves them all (ctest runs every test in a process of its own, so one test).
std::unique_ptr<TempDir> dir;
std::unique_ptr<SampleVoxels> voxels;

void runScript() {
    dir = std::make_unique<TempDir>("calc-focal-oracle");
    auto r = runCommand("cd " + q(sourceDir()) + " && " + shellQuote(STRATA_EXE) +
                        " calc samples/calc/focal.sma -q --set out=" + q(dir->path()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    voxels = std::make_unique<SampleVoxels>(sampleVoxels());
}

// A point key at millimetre resolution: face centres are far further apart.
using Key = std::tuple<long long, long long, long long>;
Key keyOf(const Point3& p) {
    return {std::llround(p.x * 1000), std::llround(p.y * 1000), std::llround(p.z * 1000)};
}

// Solid for the klei surface: a known material other than klei.
bool isSolid(const std::string& name) { return name != "klei" && name != "unknown"; }

// The surface points of the klei isosurface in voxel space (thesis 4.5.2): the centre of each
// horizontal face between a solid voxel and a klei voxel, and of each side-face portion, the
// run of layers where one solid interval (same material) faces klei in the neighbour column.
std::vector<Point3> kleiFacePoints(const SampleVoxels& sv) {
    const auto& g = sv.v.geometry;
    std::vector<Point3> out;
    for (std::uint32_t j = 0; j < g.grid.ny; ++j)
        for (std::uint32_t i = 0; i < g.grid.nx; ++i) {
            const double cx = g.grid.centreX(i), cy = g.grid.centreY(j);
            for (std::uint32_t k = 0; k + 1 < g.nz; ++k) {
                const auto lo = sv.name(i, j, k), hi = sv.name(i, j, k + 1);
                if ((isSolid(lo) && hi == "klei") || (lo == "klei" && isSolid(hi)))
                    out.push_back({cx, cy, g.zBase + double(k + 1) * g.dz});
            }
            // Side faces towards -x, +x, -y, +y.
            const std::array<std::array<int, 2>, 4> dirs{{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}};
            for (auto [di, dj] : dirs) {
                const std::int64_t ni = std::int64_t(i) + di, nj = std::int64_t(j) + dj;
                if (ni < 0 || nj < 0 || ni >= g.grid.nx || nj >= g.grid.ny) continue;
                const double fx = di ? cx + 0.5 * di * g.grid.dx : cx;
                const double fy = dj ? cy + 0.5 * dj * g.grid.dy : cy;
                std::int64_t start = -1;
                for (std::uint32_t k = 0; k <= g.nz; ++k) {
                    const bool faces = k < g.nz && isSolid(sv.name(i, j, k)) &&
                                       sv.name(std::uint32_t(ni), std::uint32_t(nj), k) == "klei";
                    const bool sameRun =
                        faces && start >= 0 && sv.name(i, j, k) == sv.name(i, j, k - 1);
                    if (start >= 0 && !sameRun) {
                        out.push_back({fx, fy, g.zBase + 0.5 * double(start + k) * g.dz});
                        start = -1;
                    }
                    if (faces && start < 0) start = k;
                }
            }
        }
    return out;
}

// The kernel sum at p: unit vectors to the centres of the 3 x 3 x 3 kernel cells of size
// (dx, dy, dz) that lie in klei voxels.
Point3 kernelSum(const SampleVoxels& sv, const Point3& p) {
    const auto& g = sv.v.geometry;
    Point3 s{0, 0, 0};
    for (int c = -1; c <= 1; ++c)
        for (int b = -1; b <= 1; ++b)
            for (int a = -1; a <= 1; ++a) {
                if (!a && !b && !c) continue;
                const Point3 d{a * g.grid.dx, b * g.grid.dy, c * g.dz};
                if (sv.nameAt({p.x + d.x, p.y + d.y, p.z + d.z}) != "klei") continue;
                const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
                s.x += d.x / len, s.y += d.y / len, s.z += d.z / len;
            }
    return s;
}

// Every face of the klei surface found in voxel space is in the script's table with the normal
// of the voxel-space kernel, unless that kernel sums to zero; nothing else is in the table.
void normalsMatchAVoxelSpaceKernelAtEveryFace() {
    std::map<Key, Point3> table;
    CsvReader csv(dir->path() / "klei_normals.csv");
    CsvRecord rec;
    ASSERT_TRUE(csv.next(rec));
    while (csv.next(rec)) {
        const Point3 p{std::stod(rec.fields.at(0)), std::stod(rec.fields.at(1)),
                       std::stod(rec.fields.at(2))};
        table[keyOf(p)] = {std::stod(rec.fields.at(3)), std::stod(rec.fields.at(4)),
                           std::stod(rec.fields.at(5))};
    }
    const auto faces = kleiFacePoints(*voxels);
    ASSERT_GT(faces.size(), 1000u);
    std::uint64_t zero = 0, found = 0;
    for (const auto& p : faces) {
        const Point3 s = kernelSum(*voxels, p);
        const double len = std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
        const auto it = table.find(keyOf(p));
        if (len < 1e-9) {
            ++zero;
            EXPECT_EQ(it, table.end()) << "a zero kernel sum at " << p.x << " " << p.y << " " << p.z;
            continue;
        }
        ASSERT_NE(it, table.end()) << "no normal at " << p.x << " " << p.y << " " << p.z;
        ++found;
        EXPECT_NEAR(it->second.x, s.x / len, 1e-6) << p.x << " " << p.y << " " << p.z;
        EXPECT_NEAR(it->second.y, s.y / len, 1e-6) << p.x << " " << p.y << " " << p.z;
        EXPECT_NEAR(it->second.z, s.z / len, 1e-6) << p.x << " " << p.y << " " << p.z;
    }
    EXPECT_EQ(found, table.size()) << "the table has points off the voxel faces";
    EXPECT_EQ(found + zero, faces.size());
}

// The flood: below each column's ground surface (top of its highest known voxel) the model is
// the sample's voxels, then water up to the water level, then nothing; the depth raster is
// that water's thickness; the rain's volume is all there (a closed boundary); and no column's
// water stands above a lower neighbour's level beyond what the stopping rule allows.
void floodKeepsTheGroundConservesWaterAndBalances() {
    const auto flooded = io::readStackNetcdf(dir->path() / "flooded.nc");
    const auto depthTif = io::readRaster(dir->path() / "water_depth.tif");
    const auto& g = voxels->v.geometry;
    const auto nx = g.grid.nx, ny = g.grid.ny;
    const double nan = std::nan("");
    std::vector<double> ground(g.grid.cellCount(), nan), depth(g.grid.cellCount(), nan);
    double volume = 0.0, rained = 0.0;
    const double area = g.grid.dx * g.grid.dy;
    for (std::uint32_t j = 0; j < ny; ++j)
        for (std::uint32_t i = 0; i < nx; ++i) {
            const auto c = i + std::size_t(nx) * j;
            for (std::uint32_t k = g.nz; k-- > 0;)
                if (voxels->name(i, j, k) != "unknown") {
                    ground[c] = g.zBase + double(k + 1) * g.dz;
                    break;
                }
            if (std::isnan(ground[c])) {
                EXPECT_TRUE(std::isnan(depthTif.at(i, j)));
                continue;
            }
            // The water interval's thickness, 0 where all the water ran off.
            const auto stack = flooded.stack({i, j});
            depth[c] = 0.0;
            for (std::size_t q = 0; q < stack.size(); ++q)
                if (flooded.materials().at(stack.material[q]).name == "water") {
                    const double base = q ? double(stack.top[q - 1]) : 0.0;
                    ASSERT_NEAR(flooded.zBase() + base, ground[c], 1e-4) << "cell " << i << "," << j;
                    depth[c] = double(stack.top[q]) - base;
                }
            // The thickness map has no value where there is no water interval.
            if (depth[c] == 0.0)
                ASSERT_TRUE(std::isnan(depthTif.at(i, j))) << "cell " << i << ", " << j;
            else
                ASSERT_NEAR(depthTif.at(i, j), depth[c], 1e-4) << "cell " << i << ", " << j;
            volume += depth[c] * area;
            rained += kRain * area;
            const double level = ground[c] + depth[c];
            for (std::uint32_t k = 0; k < g.nz; ++k) {
                const auto p = voxels->centre(i, j, k);
                const std::string want =
                    p.z < ground[c] ? voxels->name(i, j, k) : p.z <= level ? "water" : "unknown";
                ASSERT_EQ(flooded.materials().at(flooded.sample(p)).name, want)
                    << "voxel (" << i << ", " << j << ", " << k << ")";
            }
        }
    EXPECT_NEAR(volume, rained, 1e-5 * rained);
    // At balance every transfer (head difference / 5 for 4 neighbours, scaled down to what a
    // cell holds) was below the tolerance, so a column either stands less than 5 tolerances
    // above a lower neighbour or is (nearly) dry; the last iteration moves each level by at
    // most 8 more tolerances (4 transfers in, 4 out).
    const double bound = 13 * kTolerance;
    double worst = 0.0;
    std::uint64_t wetPairs = 0;
    for (std::uint32_t j = 0; j < ny; ++j)
        for (std::uint32_t i = 0; i < nx; ++i) {
            const auto c = i + std::size_t(nx) * j;
            if (std::isnan(ground[c]) || depth[c] <= 0.0) continue;
            for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const std::int64_t ni = std::int64_t(i) + di, nj = std::int64_t(j) + dj;
                if (ni < 0 || nj < 0 || ni >= nx || nj >= ny) continue;
                const auto n = std::size_t(ni) + std::size_t(nx) * std::size_t(nj);
                if (std::isnan(ground[n])) continue;
                const double above = ground[c] + depth[c] - (ground[n] + depth[n]);
                const double excess = std::min(above, depth[c]);
                worst = std::max(worst, excess);
                wetPairs += above > 0.0;
                EXPECT_LE(excess, bound) << "cell " << i << ", " << j << " above its neighbour "
                                         << ni << ", " << nj << " by " << above << " m";
            }
        }
    EXPECT_GT(wetPairs, 0u);
    ::testing::Test::RecordProperty("worst_excess_m", std::to_string(worst));
}

} // namespace

TEST(CliCalcTest, focalSampleScriptMatchesTheVoxelOracle) {
    runScript();
    ASSERT_FALSE(HasFatalFailure());
    {
        SCOPED_TRACE("normalsMatchAVoxelSpaceKernelAtEveryFace");
        normalsMatchAVoxelSpaceKernelAtEveryFace();
    }
    {
        SCOPED_TRACE("floodKeepsTheGroundConservesWaterAndBalances");
        floodKeepsTheGroundConservesWaterAndBalances();
    }
    dir.reset();
}
