#pragma once
// Thesis-sized synthetic volumes, generated once per process and cached.

#include "strata/core/VoxelVolume.hpp"

namespace strata::bench {

/// Dataset A, B or C (thesis table 3.1 sizes, uint8) in the given order; cached.
const VoxelVolume& dataset(char name, VoxelOrder order);

} // namespace strata::bench
