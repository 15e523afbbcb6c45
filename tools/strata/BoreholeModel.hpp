#pragma once
// strata convert from borehole logs (CSV, AGS): reading, reprojection, the layer-cake
// builder, warnings and the cross-validation report.

#include "ColumnsOption.hpp"
#include "Streams.hpp"

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
} // namespace CLI

namespace strata::cli {

/// The borehole options of `strata convert`.
struct BoreholeArgs {
    std::optional<std::string> intervals;   ///< intervals CSV when IN is the collars CSV
    std::optional<std::string> stratColumn; ///< file of unit codes, top to bottom
    double cellSizeM = 10.0;                ///< grid cell size, metres
    std::optional<double> marginM;          ///< margin around the holes, metres
    std::optional<double> zBaseM;           ///< model base, metres above datum
    std::vector<std::string> interp;        ///< interpolators; the first builds the model
    std::string horizons = "thickness";     ///< thicknesses, base depths or base elevations
    double idwPower = 2.0;                  ///< IDW distance exponent
    std::uint32_t neighbours = 12;          ///< k nearest for IDW and kriging
    std::uint32_t driftNeighbours = 32;     ///< k nearest for universal kriging
    double searchRadiusM = 0.0;             ///< IDW/kriging search radius, metres; 0 = none
    std::string variogram = "auto";         ///< kriging model family
    bool report = false;                    ///< print the LOOCV table
    std::optional<std::string> reportJson;  ///< write the LOOCV records as JSON
    bool strictOrder = false;               ///< contradictions are errors
    std::string srs;                        ///< SRS of the collars (override)
    std::optional<std::string> gridSrs;     ///< reproject collars to this SRS first
    std::string depthUnit = "m";            ///< CSV depth unit: m or ft
    std::string elevationUnit = "m";        ///< CSV collar elevation unit: m or ft
    std::optional<std::string> dem;         ///< top surface raster
    std::vector<std::string> legends;       ///< unit legend CSVs
    ColumnMap columns;                      ///< --columns: CSV column names by role
    bool strict = false;                    ///< every repair of the readers is an error
    double depthToleranceM = 0.001;         ///< depth differences snapped as noise, metres
};

/// Add the borehole options to the convert subcommand.
void declareBoreholeOptions(CLI::App& app, BoreholeArgs& args);

/// Read borehole logs (one file, several, or directories of them) and build the layer-cake
/// model; repairs, warnings and the report go to `s`.
StackGrid buildBoreholeModel(const std::vector<std::string>& inputs, const BoreholeArgs& args,
                             const Streams& s);

} // namespace strata::cli
