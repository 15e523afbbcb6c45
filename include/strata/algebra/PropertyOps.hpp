#pragma once
/// @file PropertyOps.hpp
/// @brief Per-interval property arithmetic (local unary): scale or offset a property column,
/// or threshold it into material classes. O(n) in the number of intervals, in parallel;
/// results are canonical (intervals that become equal merge).

#include "strata/core/StackGrid.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::algebra {

/// Multiply property `property` of every known interval by `factor` (unknown intervals hold
/// no data and keep their values). `unit` replaces the column's unit when given (e.g. a
/// factor 0.001 turning "kg/m3" into "g/cm3"). Throws ValueError if the column
/// does not exist (with a did-you-mean) or `factor` is not finite.
StackGrid scaleProperty(const StackGrid& grid, std::string_view property, double factor,
                        std::optional<std::string> unit = std::nullopt);

/// Add `offset` (in the column's unit) to property `property` of every known interval.
/// Throws ValueError if the column does not exist or `offset` is not finite.
StackGrid offsetProperty(const StackGrid& grid, std::string_view property, double offset);

/// Threshold a property into classes: a known interval with value v takes material
/// classNames[k], k = number of thresholds <= v, so class k holds [t(k-1), t(k)); a NaN value
/// and unknown intervals give unknown. `thresholds` must be finite and strictly increasing and
/// `classNames` one longer (a name may be an existing material or "unknown"). The classified
/// column is dropped (it became the material), the others are kept; the table is built as
/// reclass() builds it (input materials, then new class names, only those used).
/// Throws ValueError naming the problem otherwise.
StackGrid classifyProperty(const StackGrid& grid, std::string_view property,
                           const std::vector<double>& thresholds,
                           const std::vector<std::string>& classNames);

} // namespace strata::algebra
