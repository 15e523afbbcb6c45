// Script functions that need no operator: print and materials.

#include "Builtins.hpp"

#include <ostream>

namespace strata::script::detail {

FunctionSpec declare(std::string name, std::string group, std::vector<ParamSpec> params,
                     TypeSet result, std::string summary, std::string example, FunctionImpl impl) {
    FunctionSpec f;
    f.name = std::move(name);
    f.group = std::move(group);
    f.params = std::move(params);
    f.result = result;
    f.summary = std::move(summary);
    f.example = std::move(example);
    f.impl = std::move(impl);
    return f;
}

void addCoreFunctions(FunctionRegistry& r) {
    {
        FunctionSpec f;
        f.name = "print";
        f.group = "values";
        auto p = param("values", kAnyValue, "what to print");
        p.variadic = true;
        f.params = {p};
        f.result = kNothingT;
        f.summary = "Print values on standard output, one line, separated by spaces (models "
                    "as a summary: cells, intervals, materials).";
        f.example = "print(\"sand share:\", z)";
        f.impl = [](const CallArgs& a) {
            if (auto* out = a.context().out) {
                std::string line;
                for (const auto& v : a.rest("values"))
                    line += (line.empty() ? "" : " ") +
                            (v.type() == Type::String ? v.asString() : describeValue(v));
                *out << line << "\n";
            }
            return Value();
        };
        r.add(std::move(f));
    }
    {
        FunctionSpec f;
        f.name = "materials";
        f.group = "values";
        f.params = {param("model", kStacksT | kImageT, "a model or a slice or section")};
        f.result = kListT;
        f.summary = "The names of the materials of a model, in id order (unknown left out).";
        f.example = "print(materials(m))";
        f.impl = [](const CallArgs& a) {
            const auto& v = a["model"];
            const MaterialTable& t =
                v.type() == Type::Stacks ? v.asStacks().materials() : v.asImage().materials;
            ValueList names;
            for (std::size_t id = 1; id < t.size(); ++id)
                names.push_back(Value::string(t.entries()[id].name));
            return Value::list(std::move(names));
        };
        r.add(std::move(f));
    }
}

} // namespace strata::script::detail
