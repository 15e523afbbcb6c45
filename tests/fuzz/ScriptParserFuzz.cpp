// libFuzzer target of the map-algebra language: parse and check arbitrary bytes (nothing is
// run: a script could write files). A Program or a strata::ParseError whose message starts
// with the script's name (it is located), never a crash, a hang, a leak or another exception.
// It links only the language (strata::script_lang): the checker is fed print and materials
// plus declarations shaped like the real load, save, overlay (variadic stacks and a rule) and
// generalize (options), whose implementations are never called.

#include "Builtins.hpp"

#include "strata/script/Checker.hpp"
#include "strata/script/Functions.hpp"
#include "strata/script/Interpreter.hpp"
#include "strata/script/Parser.hpp"
#include "strata/util/Error.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {
using namespace strata::script;

FunctionSpec declared(std::string name, std::vector<ParamSpec> params, TypeSet result) {
    return detail::declare(std::move(name), "fuzz", std::move(params), result, "", "", {});
}

const FunctionRegistry& fuzzFunctions() {
    static const FunctionRegistry registry = [] {
        FunctionRegistry r;
        detail::addCoreFunctions(r);
        const TypeSet str = bit(Type::String), num = bit(Type::Number);
        const TypeSet stacks = bit(Type::Stacks);
        r.add(declared("load",
                       {param("path", str, "file"), option("var", str, Value(), "", "variable"),
                        option("legend", str, Value(), "", "legend")},
                       stacks));
        r.add(declared("save", {param("value", kAnyValue, "value"), param("path", str, "file")},
                       bit(Type::Nothing)));
        auto inputs = param("inputs", stacks, "models");
        inputs.variadic = true;
        inputs.minCount = 2;
        r.add(declared("overlay",
                       {inputs, ruleParam("rule", "inputs", str | bit(Type::Material), "rule")},
                       stacks));
        r.add(declared("generalize",
                       {param("model", stacks, "model"),
                        option("factor", num, Value::number(2), "2", "factor"),
                        option("rule", str, Value::string("majority"), "", "rule")},
                       stacks));
        r.add(declared("section",
                       {param("model", stacks, "model"), param("from", bit(Type::Point), "a"),
                        param("to", bit(Type::Point), "b")},
                       bit(Type::Image)));
        return r;
    }();
    return registry;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        auto program = parseScript(text, "fuzz.sma");
        std::map<std::string, Value> vars{{"out", parseSetValue("results")},
                                          {"n", parseSetValue("3")}};
        checkProgram(program, fuzzFunctions(), typesOf(vars));
    } catch (const strata::ParseError& e) {
        if (std::string_view(e.what()).substr(0, 8) != "fuzz.sma")
            __builtin_trap();
    }
    return 0;
}
