#include "strata/algebra/Reclass.hpp"

#include "Relabel.hpp"
#include "strata/algebra/MaterialRef.hpp"
#include "strata/util/Error.hpp"

#include <vector>

namespace strata::algebra {

StackGrid reclass(const StackGrid& grid, const std::vector<ReclassRule>& mapping,
                  std::optional<std::string> defaultTo) {
    const MaterialTable& source = grid.materials();
    MaterialTable extended = source;
    // Resolve every source first so an error names the rule before any material is added.
    std::vector<MaterialId> from;
    for (const auto& [src, dst] : mapping) {
        const MaterialId id = resolveMaterial(source, src);
        for (std::size_t r = 0; r < from.size(); ++r)
            if (from[r] == id)
                throw ValueError("reclass: material \"" + src + "\" is mapped twice (to \"" +
                                 mapping[r].second + "\" and to \"" + dst +
                                 "\"); give one target per material");
        from.push_back(id);
    }
    std::vector<MaterialId> to;
    for (const auto& rule : mapping)
        to.push_back(findOrAddMaterial(extended, rule.second));
    const MaterialId fallback =
        defaultTo ? findOrAddMaterial(extended, *defaultTo) : kUnknownMaterial;
    std::vector<MaterialId> target(source.size());
    for (std::size_t id = 0; id < source.size(); ++id)
        target[id] = id == kUnknownMaterial || !defaultTo ? MaterialId(id) : fallback;
    for (std::size_t r = 0; r < mapping.size(); ++r)
        target[from[r]] = to[r];

    std::vector<std::size_t> keep(grid.properties().size());
    for (std::size_t c = 0; c < keep.size(); ++c)
        keep[c] = c;
    std::optional<detail::Fill> fill;
    if (target[kUnknownMaterial] != kUnknownMaterial) {
        const auto& voxels = grid.voxelSource();
        const float top = voxels ? float(double(voxels->nz) * voxels->dz) : grid.maxTop();
        fill = detail::Fill{target[kUnknownMaterial], top};
    }
    return detail::buildRelabelled(grid, extended, keep, std::span<const MaterialId>(target),
                                   fill);
}

} // namespace strata::algebra
