#pragma once
// The groups of script functions; standardFunctions() adds them in this order.

#include "strata/script/Functions.hpp"
#include "strata/util/Error.hpp"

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

namespace strata::script::detail {

/// zonal_percent, distance, add_column.
void addZonalFunctions(FunctionRegistry& registry);
/// generalize, translate, rotate, mirror, reproject.
void addTransformFunctions(FunctionRegistry& registry);
/// normals, flood.
void addFocalFunctions(FunctionRegistry& registry);

/// A function declaration in one expression.
FunctionSpec declare(std::string name, std::string group, std::vector<ParamSpec> params,
                     TypeSet result, std::string summary, std::string example, FunctionImpl impl);

/// The material an argument names in `table` (resolveMaterial), errors at the argument.
MaterialId materialArg(const CallArgs& args, std::string_view param, const MaterialTable& table);
/// A number argument that must be a whole number in [lo, hi], errors at the argument.
std::int64_t integerArg(const CallArgs& args, std::string_view param, std::int64_t lo,
                        std::int64_t hi);
/// A number argument that must be finite (and > 0 if `positive`), errors at the argument.
double finiteArg(const CallArgs& args, std::string_view param, bool positive = false);
/// A string argument that must be one of `choices`, errors at the argument listing them.
std::string choiceArg(const CallArgs& args, std::string_view param,
                      const std::vector<std::string>& choices);
/// A list argument whose elements must all be strings.
std::vector<std::string> stringListArg(const CallArgs& args, std::string_view param);

} // namespace strata::script::detail

namespace strata::script::detail {

/// reclass, overlay, extract, remove, geobodies, scale_property, offset_property, classify.
void addLocalFunctions(FunctionRegistry& registry);
/// section, slice, clip, surface.
void addSubsetFunctions(FunctionRegistry& registry);
/// load, save.
void addIoFunctions(FunctionRegistry& registry);

/// Run `f`; a ValueError it throws is rethrown at argument `param` (a material or property
/// name the operator did not find is the argument's fault, not the call's).
template <class F>
auto atArgument(const CallArgs& args, std::string_view param, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const ValueError& e) {
        args.fail(param, e.what());
    }
}

/// A point argument as (x, y) map coordinates; errors at the argument unless it has 2
/// coordinates (or 3 when `allowZ`, z ignored).
field::MapPoint mapPointArg(const CallArgs& args, std::string_view param, bool allowZ = false);

} // namespace strata::script::detail
