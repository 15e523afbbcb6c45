#pragma once
/// @file Zonal.hpp
/// @brief Zonal map algebra (thesis 4.5, table 4.2 "material percentage calculation"): the
/// share of one material in every zone, zones given by a congruent stack field (e.g. the
/// stratigraphic units of the same model) or by a 2-D zone raster on the model's grid.
///
/// Computed exactly on intervals, not on samples: per cell the boundaries of the model's and
/// the zones' stacks are swept together in world heights (double), so the two may have
/// different z_base. Percent is of the zone's volume where the model is known (material not
/// unknown); the zone's whole volume is given too. Sums are taken per fixed block of cells and
/// the blocks added in cell order, so results are the same for any thread count. Cost:
/// O(intervals of both) time, O(zones) memory per thread.

#include "strata/core/StackGrid.hpp"
#include "strata/field/GridRaster.hpp"
#include "strata/field/ZoneTable.hpp"

namespace strata::algebra {

/// Options of the zonal operators.
struct ZonalOptions {
    unsigned threads = 0; ///< threads, 0 = all cores
};

/// A zonal percentage: the scalar field and the table behind it.
struct ZonalResult {
    /// The zone stacks (or, for a zone raster, the model's stacks) with a float property
    /// column "percent" (unit "%", 0-100): the zone's percentage on every interval inside a
    /// zone, NaN outside any zone and in zones where the model is unknown throughout.
    StackGrid field;
    /// One row per zone with volume, in zone order (zone material id, or increasing raster
    /// value); percent is NaN for a zone without known model volume.
    field::ZoneTable table;
};

/// Percentage of `material` in each zone of `zones`, a stack field on the model's grid whose
/// materials are the zones (unknown = no zone). The zone row's name and code are the zone
/// material's; volumes are m3. Throws ValueError if the grids differ, if `material` is unknown
/// or not in the model's table; UnsupportedError for a model in degrees.
ZonalResult zonalPercentage(const StackGrid& model, MaterialId material, const StackGrid& zones,
                            const ZonalOptions& options = {});

/// Percentage of `material` in each zone of a raster of zone numbers on the model's grid (NaN =
/// no zone): a zone is every model interval of the cells holding its number, so the zone's
/// volume is those stacks from z_base to their last top. The row's name is the zone number in
/// shortest decimal form, its code empty. Throws ValueError if the grids differ, for an
/// infinite zone number, or if `material` is unknown or not in the model's table.
ZonalResult zonalPercentage(const StackGrid& model, MaterialId material,
                            const field::ScalarRaster& zones, const ZonalOptions& options = {});

} // namespace strata::algebra
