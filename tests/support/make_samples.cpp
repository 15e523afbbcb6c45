// Writes the bundled samples into a folder (samples/ in the checkout):
// - geotop_sample.nc: a synthetic GeoTOP-style block (8 x 6 km of 100 m cells, 0.5 m voxels
//   from -50 m to +15 m NAP) with lithoklasse codes, in TNO's file layout;
// - boreholes/collars.csv, boreholes/intervals.csv: 40 borehole logs drilled into the same
//   block (formations named by their GeoTOP stratigraphic codes, depths in metres below the
//   collar), as a survey would deliver them: positions off the cell centres, a few shallow
//   hand-auger holes, depths to the centimetre.
// Deterministic: the same program writes the same samples. Usage: make_samples OUT_DIR

#include "support/GeotopFile.hpp"
#include "support/SyntheticModel.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

namespace {
using strata::test::LayeredSpec;

LayeredSpec sampleSpec() {
    LayeredSpec s;
    s.nx = 80, s.ny = 60, s.nz = 130;
    s.x0 = 98000.0, s.y0 = 486000.0, s.dx = 100.0, s.dy = 100.0;
    s.zBase = -50.0, s.dz = 0.5;
    s.layers = 9, s.lenses = 8;
    s.type = strata::VoxelType::Int8;
    s.nodata = -127;
    // Bottom to top: coarse and medium sand, clay, fine sand, peat, clay, fine sand, clayey
    // sand, made ground: a Holocene coastal sequence over Pleistocene sands.
    s.palette = {7, 6, 2, 5, 1, 2, 5, 3, 0};
    s.seed = 2026;
    return s;
}

// The formation of each palette position, bottom to top (GeoTOP stratigraphic units).
const char* kUnits[] = {"KR", "BXWI", "NAWO", "NAZA2", "NIHO", "NAWA", "NASC", "OEC", "AAOP"};
const char* kUnitNames[] = {
    "Formatie van Kreftenheye", "Formatie van Boxtel, Laagpakket van Wierden",
    "Formatie van Naaldwijk, Laagpakket van Wormer",
    "Formatie van Naaldwijk, Laagpakket van Zandvoort (gedeelte onder NIHO)",
    "Formatie van Nieuwkoop, Hollandveen Laagpakket",
    "Formatie van Naaldwijk, Laagpakket van Walcheren",
    "Formatie van Naaldwijk, Laagpakket van Schoorl", "Formatie van Echteld (gedeelte boven NIHO)",
    "Antropogene afzettingen, opgebrachte grond"};

void writeBoreholes(const LayeredSpec& s, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    std::ofstream collars(dir / "collars.csv"), intervals(dir / "intervals.csv");
    collars << "hole_id,x,y,ground_level_m,srs\n";
    intervals << "hole_id,top_depth_m,base_depth_m,unit,unit_name\n";
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 40; ++n) {
        auto i = std::uint32_t(u(rng) * s.nx), j = std::uint32_t(u(rng) * s.ny);
        double x = s.x0 + (i + 0.2 + 0.6 * u(rng)) * s.dx, y = s.y0 + (j + 0.2 + 0.6 * u(rng)) * s.dy;
        auto tops = strata::test::formationTops(s, i, j);
        const double ground = s.zBase + tops.back() * s.dz;
        // Every fifth hole is a hand auger that stops after 3 m.
        const double finalDepth = n % 5 == 4 ? 3.0 : ground - (s.zBase + 2.0);
        char id[16];
        std::snprintf(id, sizeof id, "B%02d", n + 1);
        char line[256];
        std::snprintf(line, sizeof line, "%s,%.2f,%.2f,%.2f,EPSG:28992\n", id, x, y, ground);
        collars << line;
        for (int l = int(tops.size()) - 1; l >= 0; --l) {
            const double top = ground - (s.zBase + tops[std::size_t(l)] * s.dz);
            double base = ground - (s.zBase + (l ? tops[std::size_t(l) - 1] : 0) * s.dz);
            if (top >= finalDepth) break;
            base = std::min(base, finalDepth);
            if (base - top < 0.005) continue; // pinched out here
            std::snprintf(line, sizeof line, "%s,%.2f,%.2f,%s,\"%s\"\n", id, top, base, kUnits[l],
                          kUnitNames[l]);
            intervals << line;
        }
    }
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_samples OUT_DIR\n");
        return 2;
    }
    const std::filesystem::path out = argv[1];
    auto spec = sampleSpec();
    auto v = strata::test::makeLayeredVolume(spec);
    strata::test::writeGeotopFile(v, out / "geotop_sample.nc", {.yDescending = true});
    writeBoreholes(spec, out / "boreholes");
    return 0;
}
