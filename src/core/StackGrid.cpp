#include "strata/core/StackGrid.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace strata {

StackGrid::StackGrid(Grid2D grid, double zBaseM, MaterialTable materials, OffsetArray offsets,
                     std::vector<MaterialId> material, std::vector<float> top)
    : m_grid(std::move(grid)), m_zBase(zBaseM), m_materials(std::move(materials)),
      m_offsets(std::move(offsets)), m_material(std::move(material)), m_top(std::move(top)) {
    if (m_offsets.size() != m_grid.cellCount() + 1)
        throw ValueError("stack grid: " + std::to_string(m_offsets.size()) + " offsets for " +
                         std::to_string(m_grid.cellCount()) + " cells; expected cells + 1");
    if (m_material.size() != m_top.size())
        throw ValueError("stack grid: " + std::to_string(m_material.size()) + " materials but " +
                         std::to_string(m_top.size()) + " tops");
}

void StackGrid::setMaterials(MaterialTable materials) {
    for (auto id : m_material)
        if (!materials.contains(id))
            throw ValueError("stack grid: new material table lacks id " + std::to_string(id));
    m_materials = std::move(materials);
}

std::optional<StackView> StackGrid::stackAt(double x, double y) const {
    auto c = m_grid.cellAt(x, y);
    if (!c) return std::nullopt;
    return stack(*c);
}

float StackGrid::maxTop() const {
    float best = 0.0f;
    for (std::uint64_t c = 0; c < cellCount(); ++c) {
        auto b = m_offsets[c], e = m_offsets[c + 1];
        if (e > b) best = std::max(best, m_top[e - 1]);
    }
    return best;
}

std::uint64_t StackGrid::maxStackSize() const {
    std::uint64_t best = 0;
    for (std::uint64_t c = 0; c < cellCount(); ++c)
        best = std::max(best, m_offsets[c + 1] - m_offsets[c]);
    return best;
}

void StackGrid::addProperty(PropertyColumn column) {
    if (column.values.size() != m_material.size())
        throw ValueError("property '" + column.name + "': " + std::to_string(column.values.size()) +
                         " values for " + std::to_string(m_material.size()) + " intervals");
    for (const auto& p : m_properties)
        if (p.name == column.name) throw ValueError("property '" + column.name + "' already exists");
    m_properties.push_back(std::move(column));
}

void StackGrid::setCellFlags(std::vector<std::uint8_t> flags) {
    if (!flags.empty() && flags.size() != cellCount())
        throw ValueError("cell flags: " + std::to_string(flags.size()) + " values for " +
                         std::to_string(cellCount()) + " cells");
    m_cellFlags = std::move(flags);
}

MemoryUsage StackGrid::memoryUsage() const {
    MemoryUsage m;
    m.offsetBytes = m_offsets.bytes();
    m.materialBytes = m_material.size() * sizeof(MaterialId);
    m.topBytes = m_top.size() * sizeof(float);
    for (const auto& p : m_properties) m.propertyBytes += p.values.size() * sizeof(float);
    m.flagBytes = m_cellFlags.size();
    return m;
}

namespace {
std::string cellName(const Grid2D& g, std::uint64_t cell) {
    auto c = g.cellIndex(cell);
    return "cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")";
}
} // namespace

void StackGrid::validate() const {
    m_grid.validate();
    if (!std::isfinite(m_zBase)) throw ValueError("stack grid: z_base is not finite");
    if (m_offsets.size() != cellCount() + 1 || m_offsets[0] != 0 ||
        m_offsets[cellCount()] != intervalCount())
        throw ValueError("stack grid: offsets do not span the " + std::to_string(intervalCount()) +
                         " intervals");
    for (std::uint64_t c = 0; c < cellCount(); ++c) {
        auto b = m_offsets[c], e = m_offsets[c + 1];
        if (e < b)
            throw ValueError(cellName(m_grid, c) + ": stack offsets decrease (" +
                             std::to_string(b) + " then " + std::to_string(e) + ")");
        float prev = 0.0f;
        for (auto k = b; k < e; ++k) {
            auto where = [&] {
                return cellName(m_grid, c) + ", interval " + std::to_string(k - b) + ": ";
            };
            if (!std::isfinite(m_top[k])) throw ValueError(where() + "top is not finite");
            if (!(m_top[k] > prev))
                throw ValueError(where() + "top " + shortestDecimal(m_top[k]) +
                                 " m is not above the interval below (" + shortestDecimal(prev) +
                                 " m above z_base); tops must strictly increase");
            if (!m_materials.contains(m_material[k]))
                throw ValueError(where() + "material id " + std::to_string(m_material[k]) +
                                 " is not in the material table");
            prev = m_top[k];
        }
    }
    for (const auto& p : m_properties)
        if (p.values.size() != intervalCount())
            throw ValueError("property '" + p.name + "' has the wrong number of values");
    if (!m_cellFlags.empty() && m_cellFlags.size() != cellCount())
        throw ValueError("cell flags have the wrong number of values");
}

bool StackGrid::isCanonical() const {
    for (std::uint64_t c = 0; c < cellCount(); ++c)
        if (!isCanonicalStack(c)) return false;
    return true;
}

bool StackGrid::isCanonicalStack(std::uint64_t cell) const {
    const auto b = m_offsets[cell], e = m_offsets[cell + 1];
    if (e > b && m_material[e - 1] == kUnknownMaterial) return false;
    float prev = 0.0f;
    for (auto k = b; k < e; ++k) {
        if (!(m_top[k] > prev)) return false;
        prev = m_top[k];
        if (k == b || m_material[k] != m_material[k - 1]) continue;
        bool sameProps = std::all_of(m_properties.begin(), m_properties.end(),
                                     [&](auto& p) { return samePropertyValue(p.values[k], p.values[k - 1]); });
        if (sameProps) return false;
    }
    return true;
}

} // namespace strata
