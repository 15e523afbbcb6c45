#pragma once
/// @file Normals.hpp
/// @brief Focal operation of thesis 4.5.2: normal vectors of the isosurface against an
/// isomaterial, by convolving an n x n x n Moore kernel of unit vectors (thesis 7.2.1) with
/// f_m sampled from the stacks.

#include "strata/core/StackGrid.hpp"
#include "strata/field/PointField.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

namespace strata::algebra {

/// Setup values of the normal estimate: kernel dimension and kernel cell size.
struct NormalsOptions {
    std::uint32_t kernelSize = 5;  ///< n, cells per kernel edge: odd, >= 3
    std::optional<double> cellDxM; ///< kernel cell width along x, SRS units; default grid dx
    std::optional<double> cellDyM; ///< kernel cell width along y, SRS units; default grid dy
    std::optional<double> cellDzM; ///< kernel cell height, metres; default defaultKernelDz()
    unsigned threads = 0;          ///< threads, 0 = all cores
};

/// The normals and what had to be left out.
struct IsosurfaceNormals {
    /// Unit normals at the surface points: name "normal", unit "", 3 components, pointing into
    /// the isomaterial (out of the solid). Points are face centres in a fixed order: cell
    /// after cell (row-major), interval after interval bottom up, and per interval its bottom
    /// face, its side faces towards -x, +x, -y, +y (portions bottom up), then its top face.
    field::PointField normals;
    /// Surface points left out because their kernel sum was the zero vector (the isomaterial
    /// around them is symmetric at this kernel size, so no direction is defined).
    std::uint64_t zeroVectorPoints = 0;
};

/// The kernel cell height used when none is given, metres: the source voxel height if the
/// grid came from voxels, else the median interval thickness, else 1 m for an empty grid.
double defaultKernelDz(const StackGrid& grid);

/// Normals of the isosurface against `isomaterial` (thesis 4.5.2, figure 4.5.e). The surface is
/// the set of faces of the cuboids of solid intervals (known materials other than the
/// isomaterial) that touch the isomaterial: a top face with the isomaterial above, a bottom
/// face with it below, and the portions of a side face where the neighbouring stack holds it.
/// Outside the grid, below the base and above the last top, f_m is unknown, so with
/// isomaterial "unknown" the surface includes the model's outer faces. At each face centre p
/// the kernel of n^3 cells of size (cellDx, cellDy, cellDz) is centred on p, and the normal
/// is the normalised sum of the unit vectors from p to the kernel cell centres where f_m is
/// the isomaterial (the centre cell contributes nothing). Kernel centres on a boundary belong
/// to the cell or interval f_m assigns them (east/north cell; the interval below a top).
/// The defaults follow the data (dx, dy, dz); where cells are much wider than tall the unit
/// vectors are nearly horizontal, so for a direction estimate use equal cell sizes.
/// Cost: O(faces * n^2 (n + log stack)). Throws ValueError for an even or too small kernel,
/// or a cell size that is not finite and positive.
IsosurfaceNormals isosurfaceNormals(const StackGrid& grid, MaterialId isomaterial,
                                    const NormalsOptions& options = {});

/// As above, with the isomaterial named as resolveMaterial finds it (name, code or "unknown").
IsosurfaceNormals isosurfaceNormals(const StackGrid& grid, std::string_view isomaterial,
                                    const NormalsOptions& options = {});

} // namespace strata::algebra
