#pragma once
// The groups of script functions; standardFunctions() adds them in this order.

#include "strata/script/Functions.hpp"

namespace strata::script::detail {

/// print, materials: values and models at a glance.
void addCoreFunctions(FunctionRegistry& registry);

/// Shorthands for type sets in declarations.
constexpr TypeSet kNumberT = bit(Type::Number);
constexpr TypeSet kStringT = bit(Type::String);
constexpr TypeSet kBoolT = bit(Type::Bool);
constexpr TypeSet kPointT = bit(Type::Point);
constexpr TypeSet kListT = bit(Type::List);
constexpr TypeSet kDictT = bit(Type::Dict);
constexpr TypeSet kStacksT = bit(Type::Stacks);
constexpr TypeSet kPointsT = bit(Type::Points);
constexpr TypeSet kRasterT = bit(Type::Raster);
constexpr TypeSet kImageT = bit(Type::Image);
constexpr TypeSet kZonesT = bit(Type::Zones);
constexpr TypeSet kNothingT = bit(Type::Nothing);

} // namespace strata::script::detail
