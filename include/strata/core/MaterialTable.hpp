#pragma once
/// @file MaterialTable.hpp
/// @brief Materials of a model: id (uint16) -> name, source code, optional colour; id 0 = unknown.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// Index of a material in a MaterialTable.
using MaterialId = std::uint16_t;

/// The reserved id of the unknown material (u in the thesis): no data, outside the model.
inline constexpr MaterialId kUnknownMaterial = 0;

/// An sRGB colour, 8 bits per channel.
struct Rgb {
    std::uint8_t r = 0; ///< red, 0-255
    std::uint8_t g = 0; ///< green, 0-255
    std::uint8_t b = 0; ///< blue, 0-255
    friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// One material: what users call it, its code in the source data, and how to draw it.
struct Material {
    std::string name;           ///< human-readable name, e.g. "fine sand"
    std::string code;           ///< code in the source data, e.g. GeoTOP lithok "5" or AGS "CLAY"
    std::optional<Rgb> colour;  ///< display colour, if the source gave one
    friend bool operator==(const Material&, const Material&) = default;
};

/// Dense table of materials, ids 0 .. size()-1; id 0 always exists and means unknown.
class MaterialTable {
  public:
    /// A table holding only the unknown material (name and code "unknown").
    MaterialTable();

    /// Append a material and return its id (throws ValueError past 65535 materials).
    MaterialId add(Material material);
    /// The material with this id (throws ValueError for an id not in the table).
    const Material& at(MaterialId id) const;
    /// Replace the entry of an existing id (id 0 may be renamed but stays unknown).
    void set(MaterialId id, Material material);
    /// Number of materials including unknown.
    std::size_t size() const { return m_materials.size(); }
    /// True if id names a material of this table.
    bool contains(MaterialId id) const { return id < m_materials.size(); }
    /// The id of the first material with this source code, if any.
    std::optional<MaterialId> findByCode(std::string_view code) const;
    /// All materials in id order.
    const std::vector<Material>& entries() const { return m_materials; }

    friend bool operator==(const MaterialTable&, const MaterialTable&) = default;

  private:
    std::vector<Material> m_materials;
};

} // namespace strata
