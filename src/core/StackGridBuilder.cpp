#include "strata/core/StackGridBuilder.hpp"

#include "StackAssembly.hpp"

#include "strata/util/Error.hpp"

#include <string>

namespace strata {

StackGridBuilder::StackGridBuilder(Grid2D grid, double zBaseM, MaterialTable materials)
    : m_grid(std::move(grid)), m_zBase(zBaseM), m_materials(std::move(materials)) {
    m_grid.validate();
    m_counts.reserve(m_grid.cellCount());
}

void StackGridBuilder::appendStack(std::span<const MaterialId> material,
                                   std::span<const float> top) {
    if (material.size() != top.size())
        throw ValueError("stack " + std::to_string(m_counts.size()) + ": " +
                         std::to_string(material.size()) + " materials but " +
                         std::to_string(top.size()) + " tops");
    if (m_counts.size() >= m_grid.cellCount())
        throw ValueError("more stacks than the " + std::to_string(m_grid.cellCount()) +
                         " cells of the grid");
    m_counts.push_back(material.size());
    m_material.insert(m_material.end(), material.begin(), material.end());
    m_top.insert(m_top.end(), top.begin(), top.end());
}

StackGrid StackGridBuilder::finish(std::uint64_t narrowLimit) {
    if (m_counts.size() != m_grid.cellCount())
        throw ValueError("only " + std::to_string(m_counts.size()) + " of " +
                         std::to_string(m_grid.cellCount()) + " stacks were given");
    // Verbatim, unlike buildStackGrid: readers must keep a file's stacks as written.
    OffsetArray offsets(m_counts.size() + 1, offsetWidthFor(m_material.size(), narrowLimit));
    offsets.set(m_counts.size(),
                detail::writeOffsets<std::uint64_t>(offsets, 0, m_counts, 0));
    StackGrid g(std::move(m_grid), m_zBase, std::move(m_materials), std::move(offsets),
                std::move(m_material), std::move(m_top));
    g.validate();
    return g;
}

} // namespace strata
