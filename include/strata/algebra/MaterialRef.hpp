#pragma once
/// @file MaterialRef.hpp
/// @brief How map-algebra calls name materials: by name, or by source code when no material
/// has that name; "unknown" is id 0.

#include "strata/core/MaterialTable.hpp"

#include <string_view>

namespace strata::algebra {

/// The id of the material called `ref`: the first material with that name, else the first
/// with that source code; "unknown" is kUnknownMaterial. Throws ValueError quoting `ref` and
/// suggesting the nearest name when no material matches.
MaterialId resolveMaterial(const MaterialTable& table, std::string_view ref);

/// The id of `ref` in `table` as resolveMaterial finds it, or a new material of that name
/// appended to the table (a result's new class, e.g. "sand").
MaterialId findOrAddMaterial(MaterialTable& table, std::string_view ref);

} // namespace strata::algebra
