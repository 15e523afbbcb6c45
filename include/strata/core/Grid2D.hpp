#pragma once
/// @file Grid2D.hpp
/// @brief The horizontal regular grid of an SBRT: origin, cell size, extent, SRS.

#include <cstdint>
#include <optional>
#include <string>

namespace strata {

/// Column i and row j of a grid cell (i along x, j along y).
struct CellIndex {
    std::uint32_t i = 0; ///< column, 0-based, along x
    std::uint32_t j = 0; ///< row, 0-based, along y
    friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

/// A 2D regular grid. Cell (i, j) covers [x0 + i dx, x0 + (i+1) dx) x [y0 + j dy, y0 + (j+1) dy);
/// the last column and row are closed. Cells are numbered row-major, i fastest:
/// cell = i + nx * j.
struct Grid2D {
    double x0 = 0.0;     ///< west edge of column 0, in SRS units (metres for projected SRSs)
    double y0 = 0.0;     ///< south edge of row 0, in SRS units
    double dx = 1.0;     ///< cell width along x, > 0, SRS units
    double dy = 1.0;     ///< cell height along y, > 0, SRS units
    std::uint32_t nx = 0; ///< number of columns
    std::uint32_t ny = 0; ///< number of rows
    std::string srs;     ///< SRS identifier as found in the source (e.g. "EPSG:7415"), may be empty

    /// Number of cells, nx * ny.
    std::uint64_t cellCount() const { return std::uint64_t(nx) * ny; }
    /// Linear cell number of (i, j): i + nx * j.
    std::uint64_t cellNumber(CellIndex c) const { return c.i + std::uint64_t(nx) * c.j; }
    /// Column and row of a linear cell number.
    CellIndex cellIndex(std::uint64_t cell) const {
        return {std::uint32_t(cell % nx), std::uint32_t(cell / nx)};
    }
    /// The cell containing (x, y) in SRS units, or nothing outside the grid (or for NaN).
    std::optional<CellIndex> cellAt(double x, double y) const;
    /// x of the centre of column i, SRS units.
    double centreX(std::uint32_t i) const { return x0 + (double(i) + 0.5) * dx; }
    /// y of the centre of row j, SRS units.
    double centreY(std::uint32_t j) const { return y0 + (double(j) + 0.5) * dy; }
    /// Throws ValueError naming the field if the grid is not usable (dx <= 0, NaN origin, ...).
    void validate() const;

    friend bool operator==(const Grid2D&, const Grid2D&) = default;
};

} // namespace strata
