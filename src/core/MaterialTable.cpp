#include "strata/core/MaterialTable.hpp"

#include "strata/util/Error.hpp"

#include <limits>

namespace strata {

MaterialTable::MaterialTable() { m_materials.push_back({"unknown", "unknown", std::nullopt}); }

MaterialId MaterialTable::add(Material material) {
    if (m_materials.size() > std::numeric_limits<MaterialId>::max())
        throw ValueError("material table: more than 65535 materials (adding '" + material.name +
                         "'); material ids are 16-bit");
    m_materials.push_back(std::move(material));
    return static_cast<MaterialId>(m_materials.size() - 1);
}

const Material& MaterialTable::at(MaterialId id) const {
    if (!contains(id))
        throw ValueError("material id " + std::to_string(id) + " is not in the material table (" +
                         std::to_string(m_materials.size()) + " materials)");
    return m_materials[id];
}

void MaterialTable::set(MaterialId id, Material material) {
    if (!contains(id))
        throw ValueError("material id " + std::to_string(id) + " is not in the material table");
    m_materials[id] = std::move(material);
}

std::optional<MaterialId> MaterialTable::findByCode(std::string_view code) const {
    for (std::size_t k = 0; k < m_materials.size(); ++k)
        if (m_materials[k].code == code) return static_cast<MaterialId>(k);
    return std::nullopt;
}

} // namespace strata
