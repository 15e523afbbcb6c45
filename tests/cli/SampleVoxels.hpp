#pragma once
// The voxel oracles' input: the bundled sample (samples/geotop_sample.nc) read as a dense volume,
// its voxels named by the legend, and voxel-centre / point lookups with the tie rules of f_m.

#include "CliTestUtil.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

namespace strata::test {

/// The sample's voxels with their material names ("unknown" for no data).
struct SampleVoxels {
    VoxelVolume v;
    /// Name of voxel (i, j, k).
    std::string name(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
        const auto label = v.label(i, j, k);
        if (v.nodata && label == *v.nodata) return "unknown";
        return v.legend.count(label) ? v.legend.at(label).name : std::to_string(label);
    }
    /// World centre of voxel (i, j, k): SRS units, metres above datum.
    Point3 centre(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
        const auto& g = v.geometry;
        return {g.grid.centreX(i), g.grid.centreY(j), g.zBase + (double(k) + 0.5) * g.dz};
    }
    /// Layer of the voxel holding height z (metres above datum): a voxel spans (base, top], as
    /// an interval does; nullopt below the base or above the top.
    std::optional<std::uint32_t> layerAt(double z) const {
        const auto& g = v.geometry;
        const double k = std::ceil((z - g.zBase) / g.dz) - 1.0;
        if (!(k >= 0.0 && k < double(g.nz))) return std::nullopt;
        return std::uint32_t(k);
    }
    /// Name of the voxel holding the world point p, as f_m reads the dense volume: the cell by
    /// Grid2D::cellAt, the layer by layerAt; "unknown" outside.
    std::string nameAt(const Point3& p) const {
        const auto cell = v.geometry.grid.cellAt(p.x, p.y);
        const auto k = layerAt(p.z);
        if (!cell || !k) return "unknown";
        return name(cell->i, cell->j, *k);
    }
};

/// The bundled sample with the lithoklasse legend, as the sample scripts load it.
inline SampleVoxels sampleVoxels() {
    io::VoxelNetcdfReadOptions options;
    options.legendCsv = sourceDir() / "samples/geotop_lithoklasse.csv";
    return {io::readVoxelNetcdf(sourceDir() / "samples/geotop_sample.nc", options)};
}

} // namespace strata::test
