#pragma once
/// @file Flood.hpp
/// @brief Focal operation of thesis 4.5.2 and figure 4.4: the flooding / drainage simulation.
/// Water is laid as a top interval on every stack's ground surface and moved to lower
/// neighbours, in proportion to the head difference, until no transfer exceeds a tolerance.

#include "strata/core/StackGrid.hpp"
#include "strata/field/GridRaster.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace strata::algebra {

/// Which neighbours exchange water.
enum class FloodNeighbours : std::uint8_t {
    Four = 4,  ///< the 4 edge neighbours
    Eight = 8, ///< the 8 edge and corner neighbours (corners weigh the same as edges)
};

/// What happens at the grid edge and at cells without ground.
enum class FloodBoundary : std::uint8_t {
    Closed, ///< a wall: no water leaves the model, volume is conserved
    Open,   ///< a free outfall: water drains out as if the outside were at the cell's ground
};

/// Inputs and stopping rule of the simulation.
struct FloodOptions {
    std::string water = "water"; ///< material of the water intervals (added if absent)
    /// Ground materials (names or codes); empty = every known material except the water and
    /// materials named "air". The ground surface of a stack is the top of its highest ground
    /// interval; a stack without ground takes no part (it acts as the boundary).
    std::vector<std::string> ground;
    double rainM = 0.0;         ///< water depth added to every ground cell, metres
    std::vector<double> depthM; ///< per-cell initial depth (metres, cell order); empty = none
    double toleranceM = 1e-4;   ///< stop when the largest transfer is below this, metres
    std::uint32_t maxIterations = 10000;                ///< stop after this many iterations
    FloodNeighbours neighbours = FloodNeighbours::Four; ///< exchange neighbourhood
    FloodBoundary boundary = FloodBoundary::Closed;     ///< grid edge rule
    std::uint32_t reportEvery = 1; ///< record the residual every k iterations (and the last)
    unsigned threads = 0;          ///< threads, 0 = all cores
};

/// One recorded iteration.
struct FloodStep {
    std::uint32_t iteration = 0; ///< 1-based iteration number
    double residualM = 0.0;      ///< largest transfer between two cells in it, metres of depth
    double elapsedS = 0.0;       ///< wall time since the simulation started, seconds
};

/// The flooded model and how the simulation went.
struct FloodResult {
    StackGrid grid;                 ///< input stacks with water from the ground surface up
    field::ScalarRaster depth;      ///< final water depth per cell, metres (NaN without ground)
    std::vector<FloodStep> history; ///< residual against iterations and time
    std::uint32_t iterations = 0;   ///< iterations run
    bool converged = false;         ///< the residual fell below the tolerance
    double volumeBeforeM3 = 0.0;    ///< water volume at the start, cubic metres
    double volumeAfterM3 = 0.0;     ///< water volume at the end (in the model), cubic metres
    double outflowM3 = 0.0;         ///< volume that left over an open boundary, cubic metres
};

/// Run the flooding simulation. Initial depth of a cell = the water already lying directly on
/// its ground + rainM + depthM[cell]. Each iteration (Jacobi, so the result does not depend
/// on the thread count), a cell with head H = ground + depth sends (H - H_n) / (N + 1) metres to
/// each lower neighbour n, N = 4 or 8, scaled down so it never sends more than it holds;
/// transfers are computed once per pair, so volume is conserved to rounding. The result keeps
/// every interval below the ground surface and above the water; the water's old place above
/// the ground, where no water stays, becomes unknown; property values of new intervals are
/// NaN. Throws ValueError for a negative or non-finite depth or tolerance, a depthM of the
/// wrong size, or an unknown ground material (with a did-you-mean).
FloodResult flood(const StackGrid& grid, const FloodOptions& options = {});

} // namespace strata::algebra
