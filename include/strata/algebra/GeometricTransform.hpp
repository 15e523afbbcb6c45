#pragma once
/// @file GeometricTransform.hpp
/// @brief Geometrical transformations of a model (thesis 4.5.2, table 4.2, a non-order-
/// increasing operation): translation, quarter-turn rotations and mirrors, which move whole
/// stacks exactly, and conversion to another SRS by nearest-stack resampling.
///
/// Stacks are copied unchanged (materials, tops, property values, cell flags), so every
/// operation but the SRS conversion is exactly reversible. Rotations and mirrors act in the
/// plane of the grid's SRS (x east, y north); the vertical axis, z_base and the voxel source
/// are kept. All results are built by the parallel stack builder: deterministic, canonical.

#include "strata/core/StackGrid.hpp"
#include "strata/srs/Srs.hpp"

#include <optional>

namespace strata::algebra {

/// Shift a model: x by `dxSrs` and y by `dySrs` (SRS units: the grid origin moves), z by `dzM`
/// metres (z_base moves). Throws ValueError for a non-finite shift.
StackGrid translate(const StackGrid& grid, double dxSrs, double dySrs, double dzM,
                    unsigned threads = 0);

/// The point a quarter-turn rotation turns about.
enum class RotationPivot {
    GridCentre, ///< the centre of the grid's extent: the rotated model stays centred there
    /// the origin (0, 0) of the SRS: a fixed point, so rotations compose (unlike turning about
    /// each grid's own corner, which moves with every turn)
    SrsOrigin,
};

/// Rotate a model by `quarterTurns` x 90 degrees counterclockwise seen from above (negative
/// turns clockwise; taken modulo 4, 0 copies) about `pivot`. A quarter or three-quarter turn
/// swaps nx with ny and dx with dy; the stack of input cell (i, j) lands in output cell
/// (ny-1-j, i) for +90, (nx-1-i, ny-1-j) for 180 and (j, nx-1-i) for -90 degrees.
StackGrid rotate90(const StackGrid& grid, int quarterTurns,
                   RotationPivot pivot = RotationPivot::GridCentre, unsigned threads = 0);

/// Which coordinate a mirror negates.
enum class MirrorAxis {
    X, ///< x -> -x about the grid's centre line x0 + nx dx / 2: columns reversed (east-west)
    Y, ///< y -> -y about the grid's centre line y0 + ny dy / 2: rows reversed (north-south)
};

/// Mirror a model in x or y about its centre line; the grid's extent is unchanged.
StackGrid mirror(const StackGrid& grid, MirrorAxis axis, unsigned threads = 0);

/// Options of an SRS conversion.
struct ReprojectSpec {
    /// Cell size of the output grid, target SRS units (square cells). Unset: chosen so the
    /// output has about as many cells over the model's footprint as the input has, i.e.
    /// sqrt(footprint area in the target SRS / input cell count), so cell area is about
    /// preserved (exactly so in the mean for a conformal pair of projections such as UTM).
    std::optional<double> cellSize;
    unsigned threads = 0; ///< threads, 0 = all cores
};

/// Convert a model to SRS `target` through the srs layer (srs::Transform: WGS 84 geographic,
/// UTM, UPS and local ENU frames; see srs/Transform.hpp for accuracy and domain).
///
/// The output grid is the axis-aligned bounding box, in the target SRS, of the model's
/// outline (its boundary sampled at every cell edge, at least 16 points a side). Each output
/// cell takes the input stack nearest its centre: the centre is converted back to the
/// model's SRS and the stack of the input cell containing it is copied (with its properties
/// and flags); a centre outside the input grid or outside the conversion's domain gets an
/// empty stack. Heights are carried unchanged: z_base and the tops keep their values, since
/// the supported conversions change no vertical datum (geocentric targets are refused).
/// Throws ValueError when the model has no SRS or a cell size is not > 0, UnsupportedError
/// when either SRS is not convertible or geocentric, ValueError when the model's outline
/// lies outside the target's domain. The same SRS without a cell size returns a copy.
StackGrid reproject(const StackGrid& grid, const srs::Srs& target, const ReprojectSpec& spec = {});

} // namespace strata::algebra
