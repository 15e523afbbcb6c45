#pragma once
// Private to io/netcdf: the names of the QuadStack NetCDF layout (groups, dimensions,
// variables), shared by its writer and reader. The root group is a stack file header
// (StackNetcdfHeader.hpp) with strata_format = "quadstack".

#include "strata/quadstack/QuadStack.hpp"

namespace strata::io::qsnc {

/// Value of the global attribute strata_format that marks a QuadStack file.
inline constexpr const char* kFormatName = "quadstack";
/// Version of the layout this code writes and reads.
inline constexpr int kFormatVersion = 1;

// Group "tree": one value per quadtree node, root first.
inline constexpr const char* kGroupTree = "tree";
inline constexpr const char* kDimNode = "node";

/// One uint variable of group tree per Node field.
struct NodeField {
    const char* name;                ///< variable name
    std::uint32_t quadstack::Node::*member; ///< the field
    const char* longName;            ///< CF long_name
};

/// The Node fields in the order they are stored (a node's rectangle is not stored: it follows
/// from the grid and the split rule of quadstack::CellRect).
inline constexpr NodeField kNodeFields[] = {
    {"first_child", &quadstack::Node::firstChild,
     "index of the first child (the children are consecutive, after their parent), 0 for a "
     "leaf"},
    {"entry_begin", &quadstack::Node::entryBegin, "first entry of the node's gstack"},
    {"entry_count", &quadstack::Node::entryCount,
     "entries of the node's gstack (0: the node only routes)"},
};

// Group "gstacks": one value per gstack entry (interval of a node), bottom to top per node.
inline constexpr const char* kGroupGstacks = "gstacks";
inline constexpr const char* kDimEntry = "entry";
inline constexpr const char* kVarEntryMaterial = "material";
inline constexpr const char* kVarEntryHeightfield = "heightfield";

// Group "heightfields": the heightfield pool in its storage form.
inline constexpr const char* kGroupHeightfields = "heightfields";
inline constexpr const char* kDimHeightfield = "heightfield";
inline constexpr const char* kDimWord = "word";
inline constexpr const char* kVarIndex = "index";
inline constexpr const char* kVarOwner = "owner";
inline constexpr const char* kVarWords = "words";
inline constexpr const char* kAttStep = "step_m";
inline constexpr const char* kAttBlockSize = "block_size";

} // namespace strata::io::qsnc
