#include "CliTestUtil.hpp"

#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "support/GeotopFile.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>
#include <sstream>

using namespace strata;
using namespace strata::test;

namespace {
VoxelVolume geotopVolume() {
    LayeredSpec s;
    s.nx = 30, s.ny = 20, s.nz = 64;
    s.type = VoxelType::Int8;
    s.nodata = -127;
    s.palette = {7, 6, 2, 5, 1, 2, 5, 3, 0};
    s.layers = 9;
    return makeLayeredVolume(s);
}

void writeLegend(const std::filesystem::path& p) {
    writeFile(p, "code,name,r,g,b\n0,antropogeen,200,200,200\n1,veen,157,78,64\n2,klei,0,146,0\n"
                 "3,\"kleiig zand, leem\",194,207,92\n5,zand fijn,255,255,0\n6,zand midden,243,225,6\n"
                 "7,zand grof,231,195,22\n");
}

// Points at every voxel centre of some columns plus random points, some outside the model.
std::vector<Point3> probePoints(const VoxelVolume& v) {
    const auto& g = v.geometry.grid;
    std::vector<Point3> pts;
    for (std::uint32_t j = 0; j < g.ny; j += 7)
        for (std::uint32_t i = 0; i < g.nx; i += 5)
            for (std::uint32_t k = 0; k < v.geometry.nz; ++k)
                pts.push_back({g.centreX(i), g.centreY(j), v.geometry.zBase + (k + 0.5) * v.geometry.dz});
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> x(g.x0 - 50, g.x0 + g.nx * g.dx + 50);
    std::uniform_real_distribution<double> y(g.y0 - 50, g.y0 + g.ny * g.dy + 50);
    std::uniform_real_distribution<double> z(v.geometry.zBase - 1, v.geometry.zBase + v.geometry.nz * v.geometry.dz + 1);
    for (int n = 0; n < 2000; ++n) pts.push_back({x(rng), y(rng), z(rng)});
    return pts;
}

// The label a voxel model has at a point, with the stack semantics (nullopt = unknown).
std::optional<std::int64_t> voxelAt(const VoxelVolume& v, const Point3& p) {
    auto c = v.geometry.grid.cellAt(p.x, p.y);
    double h = (p.z - v.geometry.zBase) / v.geometry.dz;
    if (!c || !(h > 0) || h > v.geometry.nz) return std::nullopt;
    auto k = std::uint32_t(std::ceil(h) - 1);
    auto label = v.label(c->i, c->j, k);
    if (v.nodata && label == *v.nodata) return std::nullopt;
    return label;
}

std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::string pointsCsv(const std::vector<Point3>& pts) {
    std::ostringstream o;
    o.precision(17);
    o << "x,y,z\n";
    for (const auto& p : pts) o << p.x << "," << p.y << "," << p.z << "\n";
    return o.str();
}

// Check strata sample output against the voxels, point by point.
void expectSampleMatchesVoxels(const std::string& csv, const std::vector<Point3>& pts,
                               const VoxelVolume& v, const std::map<std::string, std::string>& names) {
    auto rows = lines(csv);
    ASSERT_EQ(rows.size(), pts.size() + 1);
    EXPECT_EQ(rows[0], "x,y,z,code,material");
    for (std::size_t k = 0; k < pts.size(); ++k) {
        auto expected = voxelAt(v, pts[k]);
        const auto& row = rows[k + 1];
        if (!expected) {
            ASSERT_TRUE(row.ends_with(",unknown,unknown")) << row;
            continue;
        }
        auto code = std::to_string(*expected);
        auto name = names.count(code) ? names.at(code) : code;
        if (name.find(',') != std::string::npos) name = "\"" + name + "\"";
        ASSERT_TRUE(row.ends_with("," + code + "," + name)) << row << " expected " << code << " " << name;
    }
}
} // namespace

TEST(CliTest, helpListsTheCommands) {
    auto r = strataCli("--help");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (auto c : {"convert", "info", "sample"}) EXPECT_NE(r.out.find(c), std::string::npos) << c;
    for (auto c : {"convert", "info", "sample"}) {
        auto h = strataCli(std::string(c) + " --help");
        EXPECT_EQ(h.exitCode, 0) << c;
        EXPECT_NE(h.out.find("Usage"), std::string::npos) << h.out;
    }
    EXPECT_EQ(strataCli("").exitCode, 2);
    EXPECT_EQ(strataCli("frobnicate").exitCode, 2);
}

TEST(CliTest, geotopFileConvertsAndSamplesLikeItsVoxels) {
    TempDir dir("cli_geotop");
    auto v = geotopVolume();
    writeGeotopFile(v, dir / "geotop.nc", {.yDescending = true});
    writeLegend(dir / "legend.csv");
    auto r = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "stacks.nc") + " --legend " +
                    q(dir / "legend.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(io::isStackNetcdf(dir / "stacks.nc"));
    auto dump = runCommand("ncdump -h " + q(dir / "stacks.nc"));
    ASSERT_EQ(dump.exitCode, 0) << dump.err;
    EXPECT_NE(dump.out.find("sample_dimension"), std::string::npos);

    auto pts = probePoints(v);
    writeFile(dir / "points.csv", pointsCsv(pts));
    std::map<std::string, std::string> names = {{"0", "antropogeen"}, {"1", "veen"}, {"2", "klei"},
        {"3", "kleiig zand, leem"}, {"5", "zand fijn"}, {"6", "zand midden"}, {"7", "zand grof"}};
    auto s = strataCli("sample " + q(dir / "stacks.nc") + " --points " + q(dir / "points.csv"));
    ASSERT_EQ(s.exitCode, 0) << s.err;
    expectSampleMatchesVoxels(s.out, pts, v, names);
    // Sampling the voxel file directly gives the same answers, and --out writes the same CSV.
    auto s2 = strataCli("sample " + q(dir / "geotop.nc") + " --legend " + q(dir / "legend.csv") +
                     " --points " + q(dir / "points.csv") + " --out " + q(dir / "out.csv"));
    ASSERT_EQ(s2.exitCode, 0) << s2.err;
    EXPECT_EQ(readFile(dir / "out.csv"), s.out);
}

TEST(CliTest, infoJsonHasTheDocumentedKeys) {
    TempDir dir("cli_info");
    auto v = geotopVolume();
    writeGeotopFile(v, dir / "geotop.nc");
    ASSERT_EQ(strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "stacks.nc")).exitCode, 0);
    auto r = strataCli("info --json " + q(dir / "stacks.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    auto g = buildStacks(v);
    EXPECT_EQ(j["stacks"].get<std::uint64_t>(), g.cellCount());
    EXPECT_EQ(j["intervals"].get<std::uint64_t>(), g.intervalCount());
    EXPECT_EQ(j["total_bytes"].get<std::uint64_t>(), g.memoryUsage().totalBytes());
    EXPECT_NEAR(j["bits_per_voxel"].get<double>(), g.memoryUsage().bitsPerVoxel(v.geometry.voxelCount()), 1e-9);
    EXPECT_EQ(j["srs"].get<std::string>(), "EPSG:7415");
    ASSERT_TRUE(j["materials"].is_array());
    std::uint64_t sum = 0;
    for (const auto& m : j["materials"]) sum += m["intervals"].get<std::uint64_t>();
    EXPECT_EQ(sum, g.intervalCount());
    auto text = strataCli("info " + q(dir / "stacks.nc"));
    ASSERT_EQ(text.exitCode, 0);
    EXPECT_NE(text.out.find("bits/voxel"), std::string::npos);
    EXPECT_NE(text.out.find("EPSG:7415"), std::string::npos);
}

TEST(CliTest, stacksBackToVoxelsReproduceTheInput) {
    TempDir dir("cli_back");
    auto v = geotopVolume();
    writeGeotopFile(v, dir / "geotop.nc");
    ASSERT_EQ(strataCli("convert -q " + q(dir / "geotop.nc") + " " + q(dir / "stacks.nc")).exitCode, 0);
    auto r = strataCli("convert " + q(dir / "stacks.nc") + " " + q(dir / "voxels.nc"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto back = io::readVoxelNetcdf(dir / "voxels.nc");
    ASSERT_EQ(back.geometry.nz, v.geometry.nz);
    ASSERT_EQ(back.geometry.grid.nx, v.geometry.grid.nx);
    ASSERT_EQ(back.nodata, v.nodata);
    for (std::uint32_t j = 0; j < v.geometry.grid.ny; ++j)
        for (std::uint32_t i = 0; i < v.geometry.grid.nx; ++i)
            for (std::uint32_t k = 0; k < v.geometry.nz; ++k)
                ASSERT_EQ(back.label(i, j, k), v.label(i, j, k)) << i << "," << j << "," << k;
    // And raw voxels with a sidecar.
    auto raw = strataCli("convert " + q(dir / "stacks.nc") + " " + q(dir / "raw.json"));
    ASSERT_EQ(raw.exitCode, 0) << raw.err;
    ASSERT_EQ(strataCli("convert " + q(dir / "raw.json") + " " + q(dir / "again.nc")).exitCode, 0);
    EXPECT_EQ(io::readStackNetcdf(dir / "again.nc"), io::readStackNetcdf(dir / "stacks.nc"));
}

TEST(CliTest, bundledSampleConvertsAndAgreesWithItsVoxels) {
    TempDir dir("cli_sample");
    auto sample = sourceDir() / "samples" / "geotop_sample.nc";
    auto legend = sourceDir() / "samples" / "geotop_lithoklasse.csv";
    auto r = strataCli("convert " + q(sample) + " " + q(dir / "s.nc") + " --legend " + q(legend));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto v = io::readVoxelNetcdf(sample);
    auto pts = probePoints(v);
    writeFile(dir / "points.csv", pointsCsv(pts));
    auto s = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "points.csv"));
    ASSERT_EQ(s.exitCode, 0) << s.err;
    std::map<std::string, std::string> names;
    for (const auto& [code, m] : io::readLegendCsv(legend)) names[std::to_string(code)] = m.name;
    expectSampleMatchesVoxels(s.out, pts, v, names);
}

TEST(CliTest, gdalReadsTheStackFileWithoutStrata) {
    TempDir dir("cli_gdal");
    auto v = geotopVolume();
    writeGeotopFile(v, dir / "geotop.nc");
    ASSERT_EQ(strataCli("convert -q " + q(dir / "geotop.nc") + " " + q(dir / "stacks.nc")).exitCode, 0);
    auto r = runCommand("gdalmdiminfo " + q(dir / "stacks.nc"));
    ASSERT_EQ(r.exitCode, 0) << "gdalmdiminfo (Debian package gdal-bin) must be installed: "
                             << r.err;
    auto j = nlohmann::json::parse(r.out);
    const auto& arrays = j.at("arrays");
    for (auto name : {"stack_size", "material", "top", "x", "y", "material_name"})
        EXPECT_TRUE(arrays.contains(name)) << name;
    EXPECT_EQ(arrays.at("stack_size").at("attributes").at("sample_dimension"), "interval");
    // Georeferenced through the CF grid mapping: GDAL knows where the model lies.
    ASSERT_TRUE(arrays.at("top").contains("srs"));
    auto wkt = arrays.at("top").at("srs").at("wkt").get<std::string>();
    EXPECT_NE(wkt.find("Amersfoort / RD New"), std::string::npos) << wkt;
    EXPECT_NE(wkt.find("Oblique Stereographic"), std::string::npos) << wkt;
    auto g = buildStacks(v);
    EXPECT_EQ(arrays.at("top").at("dimension_size")[0].get<std::uint64_t>(), g.intervalCount());
}

TEST(CliTest, convertWritesVtuForParaView) {
    TempDir dir("cli_vtu");
    auto v = geotopVolume();
    writeGeotopFile(v, dir / "geotop.nc");
    auto r = strataCli("convert " + q(dir / "geotop.nc") + " " + q(dir / "m.vtu"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto head = readFile(dir / "m.vtu").substr(0, 200);
    EXPECT_NE(head.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos) << head;
    auto bad = strataCli("info " + q(dir / "m.vtu"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("export format"), std::string::npos) << bad.err;
}
