// Argument checks shared by the function bindings; errors point at the argument.

#include "Builtins.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>

namespace strata::script::detail {

MaterialId materialArg(const CallArgs& args, std::string_view param, const MaterialTable& table) {
    try {
        return algebra::resolveMaterial(table, args[param].asString());
    } catch (const ValueError& e) {
        args.fail(param, e.what());
    }
}

std::int64_t integerArg(const CallArgs& args, std::string_view param, std::int64_t lo,
                        std::int64_t hi) {
    double v = args[param].asNumber();
    if (!(v >= double(lo) && v <= double(hi)) || std::floor(v) != v)
        args.fail(param, std::string(param) + " = " + shortestDecimal(v) +
                             " must be a whole number from " + std::to_string(lo) + " to " +
                             std::to_string(hi));
    return std::int64_t(v);
}

double finiteArg(const CallArgs& args, std::string_view param, bool positive) {
    double v = args[param].asNumber();
    if (!std::isfinite(v) || (positive && !(v > 0.0)))
        args.fail(param, std::string(param) + " = " + shortestDecimal(v) + " must be a " +
                             (positive ? "positive " : "finite ") + "number");
    return v;
}

std::string choiceArg(const CallArgs& args, std::string_view param,
                      const std::vector<std::string>& choices) {
    const std::string& v = args[param].asString();
    for (const auto& c : choices)
        if (c == v)
            return v;
    std::string list;
    for (const auto& c : choices)
        list += (list.empty() ? "\"" : ", \"") + c + "\"";
    auto near = closestMatch(v, choices);
    args.fail(param, std::string(param) + " = \"" + v + "\" is not one of " + list +
                         (near ? " (did you mean \"" + *near + "\"?)" : ""));
}

std::vector<std::string> stringListArg(const CallArgs& args, std::string_view param) {
    std::vector<std::string> out;
    for (const auto& v : args[param].asList()) {
        if (v.type() != Type::String)
            args.fail(param, std::string(param) + " must list strings (material names), not " +
                                 typeName(v.type()));
        out.push_back(v.asString());
    }
    return out;
}

} // namespace strata::script::detail

namespace strata::script::detail {

field::MapPoint mapPointArg(const CallArgs& args, std::string_view param, bool allowZ) {
    const auto& c = args[param].asPoint();
    if (c.size() != 2 && !(allowZ && c.size() == 3))
        args.fail(param, std::string(param) + " must be a map point (x, y) in the model's SRS "
                                              "units");
    return {c[0], c[1]};
}

} // namespace strata::script::detail
