#pragma once
/// @file GeoAtom.hpp
/// @brief The geo-atom <p, Z, z(p)> (Goodchild et al. 2007; thesis 4.2) and the two kinds of
/// geo-field discretisation that Strata's models and formats use.

#include "strata/core/StackGrid.hpp"

#include <string_view>

namespace strata::field {

/// A geo-atom: the value `value` of property `property` at location `p`.
template <class Value> struct GeoAtom {
    Point3 p;                  ///< location: x, y in SRS units, z metres above datum
    std::string_view property; ///< the property Z, e.g. "material"
    Value value;               ///< z(p)
};

/// The material geo-atom <p, M, f_m(p)> of thesis equation 4.1.
using MaterialAtom = GeoAtom<MaterialId>;

/// Name of the material property in geo-atoms and coverages.
inline constexpr std::string_view kMaterialProperty = "material";

/// How a geo-field turns its discretisation into values (thesis table 4.1).
enum class FieldKind {
    /// Tessellation-based (TBGF): every point of a tile takes the tile's value. SBRT material
    /// fields are TBGFs: a 2D regular grid (F3) of 1-D irregular tessellations (F1).
    TessellationBased,
    /// Sampled and interpolated (S&IBGF): values at sample points, interpolated in between
    /// (borehole logs, DEM posts, normals of a focal operation).
    SampledInterpolated,
};

} // namespace strata::field
