// The .vtu export read back by VTK's own XML reader (python3-vtk9), the reader ParaView uses.

#include "strata/io/vtk/VtuExport.hpp"

#include "strata/core/StackGridBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/RunCommand.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace strata;
using namespace strata::test;
using strata::io::writeVtu;

namespace {
// Reads the file with vtkXMLUnstructuredGridReader and prints: cells points volume
// material-sum first-material-name bounds.
const char* kVtkProbe = R"PY(
import sys, vtk
r = vtk.vtkXMLUnstructuredGridReader()
r.SetFileName(sys.argv[1])
r.Update()
if r.GetErrorCode() != 0:
    sys.exit("vtk reader error %d" % r.GetErrorCode())
g = r.GetOutput()
vol = 0.0
for c in range(g.GetNumberOfCells()):
    b = g.GetCell(c).GetBounds()
    vol += (b[1] - b[0]) * (b[3] - b[2]) * (b[5] - b[4])
m = g.GetCellData().GetArray("material")
msum = sum(int(m.GetTuple1(c)) for c in range(g.GetNumberOfCells()))
names = g.GetFieldData().GetAbstractArray("material_names")
print(g.GetNumberOfCells(), g.GetNumberOfPoints(), repr(vol), msum, names.GetValue(1).replace(" ", "_"),
      " ".join(repr(v) for v in g.GetBounds()))
)PY";

struct Probe {
    std::uint64_t cells = 0, points = 0, materialSum = 0;
    double volume = 0;
    std::string name1;
    double bounds[6] = {};
};

Probe probe(const TempDir& dir, const std::filesystem::path& vtu) {
    writeFile(dir / "probe.py", kVtkProbe);
    auto r = runCommand("/usr/bin/python3 " + shellQuote((dir / "probe.py").string()) + " " +
                        shellQuote(vtu.string()));
    EXPECT_EQ(r.exitCode, 0) << "VTK's reader (Debian package python3-vtk9) must read the file: "
                             << r.err;
    Probe p;
    std::istringstream in(r.out);
    in >> p.cells >> p.points >> p.volume >> p.materialSum >> p.name1;
    for (double& b : p.bounds) in >> b;
    return p;
}
} // namespace

TEST(VtuWriterTest, vtkReadsTheHexahedraOfEveryKnownInterval) {
    TempDir dir("vtu");
    LayeredSpec s;
    s.nx = 7, s.ny = 5, s.nz = 20, s.dz = 0.5;
    s.nodata = 255;
    auto g = buildStacks(makeLayeredVolume(s));
    auto t = g.materials();
    t.set(1, {"fine sand", t.at(1).code, std::nullopt});
    g.setMaterials(t);
    auto sum = writeVtu(g, dir / "m.vtu");
    std::uint64_t known = 0, materialSum = 0;
    double volume = 0;
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        auto st = g.stack(c);
        for (std::size_t k = 0; k < st.size(); ++k) {
            if (st.material[k] == kUnknownMaterial) continue;
            ++known;
            materialSum += st.material[k];
            volume += (st.top[k] - (k ? st.top[k - 1] : 0.0f)) * s.dx * s.dy;
        }
    }
    EXPECT_EQ(sum.cells, known);
    auto p = probe(dir, dir / "m.vtu");
    EXPECT_EQ(p.cells, known);
    EXPECT_EQ(p.points, sum.points);
    EXPECT_EQ(p.materialSum, materialSum);
    EXPECT_NEAR(p.volume, volume, 1e-6 * volume);
    EXPECT_EQ(p.name1, "fine_sand");
    EXPECT_DOUBLE_EQ(p.bounds[0], s.x0);
    EXPECT_DOUBLE_EQ(p.bounds[1], s.x0 + s.nx * s.dx);
    EXPECT_DOUBLE_EQ(p.bounds[4], s.zBase);
}

TEST(VtuWriterTest, unknownIntervalsAndEmptyStacksAreLeftOutAndPropertiesTravel) {
    TempDir dir("vtu_props");
    MaterialTable t;
    t.add({"clay", "2", std::nullopt});
    StackGridBuilder b({1e7, 1e7, 0.1, 0.1, 2, 1, "EPSG:28992"}, -3.0, t);
    std::vector<MaterialId> m0{0, 1};
    std::vector<float> t0{1.0f, 1.5f};
    b.appendStack(m0, t0);
    b.appendStack({}, {});
    auto g = b.finish();
    g.addProperty({"density", "kg/m3", {0.0f, 1800.0f}});
    auto sum = writeVtu(g, dir / "p.vtu");
    EXPECT_EQ(sum.cells, 1u);
    EXPECT_EQ(sum.points, 8u);
    auto p = probe(dir, dir / "p.vtu");
    EXPECT_EQ(p.cells, 1u);
    EXPECT_NEAR(p.volume, 0.5 * 0.01, 1e-9);
    EXPECT_DOUBLE_EQ(p.bounds[0], 1e7);     // Float64 points keep huge coordinates exact
    EXPECT_DOUBLE_EQ(p.bounds[4], -2.0);    // the unknown interval below is not drawn, nor its points
    EXPECT_DOUBLE_EQ(p.bounds[5], -1.5);
}

TEST(VtuWriterTest, failedWriteKeepsTheOldFile) {
    TempDir dir("vtu_fail");
    writeFile(dir / "blocker", "x");
    MaterialTable t;
    StackGridBuilder b({0, 0, 1, 1, 1, 1, ""}, 0.0, t);
    b.appendStack({}, {});
    auto g = b.finish();
    EXPECT_THROW(writeVtu(g, dir / "blocker" / "m.vtu"), Error);
    EXPECT_EQ(readFile(dir / "blocker"), "x");
}
