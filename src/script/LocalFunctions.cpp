// Local and object operators: reclass, overlay, extract, remove, geobodies and the property
// operators.

#include "Builtins.hpp"

#include "strata/algebra/ObjectOps.hpp"
#include "strata/algebra/Overlay.hpp"
#include "strata/algebra/PropertyOps.hpp"
#include "strata/algebra/Reclass.hpp"
#include "strata/script/Rule.hpp"
#include "strata/util/Error.hpp"

namespace strata::script::detail {

namespace {
const ParamSpec kModel = param("model", kStacksT, "the model");

Value reclassImpl(const CallArgs& a) {
    std::vector<algebra::ReclassRule> mapping;
    for (const auto& [from, to] : a["mapping"].asDict()) {
        if (to.type() != Type::String)
            a.fail("mapping", "the mapping's values must be material names (strings); \"" + from +
                                  "\" maps to a " + typeName(to.type()));
        mapping.emplace_back(from, to.asString());
    }
    std::optional<std::string> def;
    if (a.given("default"))
        def = a["default"].asString();
    try {
        return Value::stacks(algebra::reclass(a["model"].asStacks(), mapping, def));
    } catch (const ValueError& e) {
        a.fail("mapping", e.what());
    }
}

Value overlayImpl(const CallArgs& a) {
    const auto& inputs = a.rest("inputs");
    std::vector<const StackGrid*> grids;
    std::vector<const MaterialTable*> tables;
    std::vector<RuleOperand> operands;
    for (const auto& v : inputs) {
        grids.push_back(&v.asStacks());
        tables.push_back(&v.asStacks().materials());
        RuleOperand op{&v.asStacks().materials(), {}};
        for (const auto& p : v.asStacks().properties())
            op.properties.push_back(p.name);
        operands.push_back(std::move(op));
    }
    auto merged = mergeOperandMaterials(tables);
    CompiledRule rule(a["rule"].asRule(), std::move(operands), merged, *a.context().variables);
    algebra::OverlayOptions o;
    o.threads = a.context().threads;
    o.ruleReadsMaterialsOnly = !rule.usesProperties();
    o.keepProperties = a["properties"].asBool();
    return Value::stacks(algebra::overlay(
        grids, merged.table,
        [&rule](const algebra::OverlayPiece& p) { return rule.evaluate(p.material, p.properties); },
        o));
}
} // namespace

void addLocalFunctions(FunctionRegistry& r) {
    const std::string group = "local and object";
    r.add(declare(
        "reclass", group,
        {kModel, param("mapping", kDictT, "{\"from\": \"to\", ...}: source material -> class"),
         option("default", kStringT, Value(), "keep",
                "class of every known material not in the mapping (default: keep it)")},
        kStacksT,
        "Reclassification: every interval's material mapped to a class; a new name makes a "
        "new material; unknown stays unknown unless mapped.",
        "sand = reclass(m, {\"zand fijn\": \"sand\", \"zand grof\": \"sand\"}, default = "
        "\"other\")",
        reclassImpl));
    {
        auto inputs = param("inputs", kStacksT, "two or more congruent models: a, b, c ...");
        inputs.variadic = true;
        inputs.minCount = 2;
        r.add(declare(
            "overlay", group,
            {inputs,
             ruleParam("rule", "inputs", kStringT | bit(Type::Material),
                       "the material of each piece: a, b, ... or a name"),
             option("properties", kBoolT, Value::boolean(false), "false",
                    "carry every input's property columns onto the pieces (\"a.density\" where "
                    "two inputs share a name; NaN where an input has no interval)")},
            kStacksT,
            "Overlay: the stacks split at the union of their boundaries and each piece given "
            "the rule's material (a, b, ...: the inputs' materials there; a.density: a "
            "property).",
            "wet = overlay(m, w, if(b == \"water\", b, a))", overlayImpl));
    }
    r.add(declare(
        "extract", group, {kModel, param("material", kStringT, "the material to keep")}, kStacksT,
        "Object identification: only the material is kept, the rest is unknown.",
        "klei = extract(m, \"klei\")", [](const CallArgs& a) {
            return Value::stacks(atArgument(a, "material", [&] {
                return algebra::extractMaterial(a["model"].asStacks(), a["material"].asString());
            }));
        }));
    r.add(declare("remove", group,
                  {kModel, param("material", kStringT, "the material to remove"),
                   option("collapse", kBoolT, Value::boolean(false), "false",
                          "close the gap: the intervals above drop by the removed thickness")},
                  kStacksT,
                  "Object identification: the material's intervals become unknown (or are cut "
                  "out with collapse = true).",
                  "r = remove(m, \"antropogeen\", collapse = true)", [](const CallArgs& a) {
                      algebra::RemoveOptions o;
                      o.collapse = a["collapse"].asBool();
                      return Value::stacks(atArgument(a, "material", [&] {
                          return algebra::removeMaterial(a["model"].asStacks(),
                                                         a["material"].asString(), o);
                      }));
                  }));
    r.add(declare(
        "geobodies", group,
        {kModel, option("material", kStringT, Value(), "every material", "the material to label"),
         option("connectivity", kNumberT, Value::number(4), "4",
                "4 (edge) or 8 (edge and corner) neighbouring stacks")},
        kStacksT,
        "Connected geobodies labelled 1..N in a property column 'body' (0 elsewhere); "
        "intervals connect across neighbouring stacks where their heights overlap.",
        "bodies = geobodies(m, \"zand grof\", connectivity = 8)", [](const CallArgs& a) {
            algebra::GeobodyOptions o;
            auto n = integerArg(a, "connectivity", 4, 8);
            if (n != 4 && n != 8)
                a.fail("connectivity", "connectivity must be 4 or 8");
            o.connectivity = n == 4 ? algebra::Connectivity::Four : algebra::Connectivity::Eight;
            o.threads = a.context().threads;
            std::optional<std::string_view> material;
            if (a.given("material"))
                material = a["material"].asString();
            return Value::stacks(atArgument(a, "material", [&] {
                return algebra::labelGeobodies(a["model"].asStacks(), material, o).grid;
            }));
        }));
    r.add(declare("scale_property", group,
                  {kModel, param("property", kStringT, "the property column"),
                   param("factor", kNumberT, "the factor"),
                   option("unit", kStringT, Value(), "unchanged", "the new unit (UCUM)")},
                  kStacksT, "A property column multiplied by a factor on every known interval.",
                  "g = scale_property(m, \"density\", 0.001, unit = \"g/cm3\")",
                  [](const CallArgs& a) {
                      std::optional<std::string> unit;
                      if (a.given("unit"))
                          unit = a["unit"].asString();
                      double factor = finiteArg(a, "factor");
                      return Value::stacks(atArgument(a, "property", [&] {
                          return algebra::scaleProperty(a["model"].asStacks(),
                                                        a["property"].asString(), factor, unit);
                      }));
                  }));
    r.add(declare("offset_property", group,
                  {kModel, param("property", kStringT, "the property column"),
                   param("offset", kNumberT, "added value, in the column's unit")},
                  kStacksT, "A value added to a property column on every known interval.",
                  "t = offset_property(m, \"temperature\", -273.15)", [](const CallArgs& a) {
                      double offset = finiteArg(a, "offset");
                      return Value::stacks(atArgument(a, "property", [&] {
                          return algebra::offsetProperty(a["model"].asStacks(),
                                                         a["property"].asString(), offset);
                      }));
                  }));
    r.add(
        declare("classify", group,
                {kModel, param("property", kStringT, "the property column"),
                 param("thresholds", kListT, "increasing class limits, in the column's unit"),
                 param("classes", kListT, "class names, one more than the thresholds")},
                kStacksT,
                "A property thresholded into material classes: class k holds values from threshold "
                "k-1 up to (not including) threshold k.",
                "d = classify(m, \"density\", [1600, 1900], [\"light\", \"medium\", \"dense\"])",
                [](const CallArgs& a) {
                    std::vector<double> limits;
                    for (const auto& v : a["thresholds"].asList()) {
                        if (v.type() != Type::Number)
                            a.fail("thresholds", "thresholds must be numbers, not " +
                                                     std::string(typeName(v.type())));
                        limits.push_back(v.asNumber());
                    }
                    return Value::stacks(algebra::classifyProperty(a["model"].asStacks(),
                                                                   a["property"].asString(), limits,
                                                                   stringListArg(a, "classes")));
                }));
}

} // namespace strata::script::detail
