#pragma once
// Private to io/borehole: the horizontal grid of a layer-model NetCDF file and its (layer,)
// y, x variables read into memory with their fill values as NaN.

#include "io/common/NetcdfFile.hpp"

#include "strata/core/Grid2D.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace strata::io::detail {

/// The x / y dimensions of a layer model and how file indices map to Grid2D cells.
struct LayerGridAxes {
    Grid2D grid;              ///< cells, south-west origin, cell size
    int xDim = -1;            ///< netCDF id of the x dimension
    int yDim = -1;            ///< netCDF id of the y dimension
    bool xDescending = false; ///< file x coordinates decrease with the index
    bool yDescending = false; ///< file y coordinates decrease with the index (north first)

    /// File index along x of grid column i.
    std::size_t fileX(std::uint32_t i) const { return xDescending ? grid.nx - 1 - i : i; }
    /// File index along y of grid row j (row 0 is the south row).
    std::size_t fileY(std::uint32_t j) const { return yDescending ? grid.ny - 1 - j : j; }
};

/// Find x and y among the two dimensions of the top variable and fit a regular grid to
/// their cell-centre coordinate variables (one-cell axes use the delr / delc global
/// attributes or a `resolution` attribute). Throws ParseError naming the file and variable.
LayerGridAxes readLayerAxes(const NetcdfFile& file, int topVar, const std::string& topName,
                            bool compressed);

/// A (layer, y, x) or (y, x) variable in memory, fill values replaced by NaN.
struct GridVariable {
    std::string name;            ///< variable name, for messages
    std::vector<double> values;  ///< in file order
    std::size_t strideX = 0;     ///< index step along x
    std::size_t strideY = 0;     ///< index step along y
    std::size_t strideLayer = 0; ///< index step along the layer dimension (0 for 2-D)

    /// Value at layer k and file indices (fx, fy).
    double at(std::size_t k, std::size_t fx, std::size_t fy) const {
        return values[k * strideLayer + fy * strideY + fx * strideX];
    }
};

/// Read a variable over exactly the x, y dimensions (and `layerDim` if given, in any order);
/// the decoded size is checked against the file size first.
GridVariable readGridVariable(const NetcdfFile& file, int var, const LayerGridAxes& axes,
                              std::optional<int> layerDim, bool compressed);

/// The dimension of a 3-D variable that is neither x nor y (ParseError unless it has one).
int layerDimension(const NetcdfFile& file, int var, const LayerGridAxes& axes);

/// The unit codes along the layer dimension from a string, char or numeric variable, or
/// "1", "2", ... if `var` is empty. ParseError for empty or repeated codes.
std::vector<std::string> readLayerNames(const NetcdfFile& file, std::optional<int> var,
                                        int layerDim);

} // namespace strata::io::detail
