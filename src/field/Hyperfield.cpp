#include "strata/field/Hyperfield.hpp"

#include "strata/util/Error.hpp"

#include <string>

namespace strata::field {

MaterialAtom StackHyperfield::representative(CellIndex cell, std::size_t k) const {
    auto f = lower(cell);
    if (k >= f.stack.size())
        throw ValueError("cell (" + std::to_string(cell.i) + ", " + std::to_string(cell.j) +
                         ") has " + std::to_string(f.stack.size()) + " intervals, no interval " +
                         std::to_string(k));
    const double top = f.topZ(k), bottom = f.bottomZ(k);
    double z = 0.5 * (top + bottom);
    if (const auto& src = m_grid.voxelSource(); src && top - bottom >= src->dz)
        z = top - 0.5 * src->dz;
    Point3 p{upper().centreX(cell.i), upper().centreY(cell.j), z};
    return {p, kMaterialProperty, f.stack.material[k]};
}

Point3 voxelCentroid(const VoxelGeometry& g, std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    return {g.grid.centreX(i), g.grid.centreY(j), g.zBase + (double(k) + 0.5) * g.dz};
}

} // namespace strata::field
