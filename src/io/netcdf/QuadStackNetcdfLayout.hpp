#pragma once
// Private to io/netcdf: the names of the QuadStack NetCDF layout (groups, dimensions,
// variables), shared by its writer and reader. The root group is a stack file header
// (StackNetcdfHeader.hpp) with strata_format = "quadstack".

#include "strata/quadstack/QuadStack.hpp"

namespace strata::io::qsnc {

/// Value of the global attribute strata_format that marks a QuadStack file.
inline constexpr const char* kFormatName = "quadstack";
/// Version of the layout this code writes and reads (1, the pool's words as stored in
/// memory, was never released and is not read).
inline constexpr int kFormatVersion = 2;

// Group "tree": one value per quadtree node, root first, children numbered breadth first.
inline constexpr const char* kGroupTree = "tree";
inline constexpr const char* kDimNode = "node";
inline constexpr const char* kVarSplit = "split";
inline constexpr const char* kVarEntryCount = "entry_count";

// Group "gstacks": one value per gstack entry (interval of a node), bottom to top per node.
inline constexpr const char* kGroupGstacks = "gstacks";
inline constexpr const char* kDimEntry = "entry";
inline constexpr const char* kVarEntryMaterial = "material";
inline constexpr const char* kVarHeightfieldRef = "heightfield_ref";

// Group "heightfields": the residual stream of every heightfield (QuadStackNetcdfCodec.hpp).
inline constexpr const char* kGroupHeightfields = "heightfields";
inline constexpr const char* kDimResidualByte = "residual_byte";
inline constexpr const char* kVarResiduals = "residuals";

} // namespace strata::io::qsnc
