// Writes the bundled sample model: a synthetic GeoTOP-style block (8 x 6 km of 100 m cells,
// 0.5 m voxels from -50 m to +15 m NAP) with lithoklasse codes, in TNO's file layout.
// Usage: make_geotop_sample OUT.nc

#include "support/GeotopFile.hpp"
#include "support/SyntheticModel.hpp"

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_geotop_sample OUT.nc\n");
        return 2;
    }
    strata::test::LayeredSpec s;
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
    auto v = strata::test::makeLayeredVolume(s);
    strata::test::writeGeotopFile(v, argv[1], {.yDescending = true});
    return 0;
}
