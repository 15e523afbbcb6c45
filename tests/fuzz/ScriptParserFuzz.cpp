// libFuzzer target of the map-algebra language: parse and check arbitrary bytes (nothing is
// run: a script could write files). It checks against the operator functions plus load and
// save declared here with the parameters of the real ones, so the target links no file
// format library. A Program or a strata::ParseError whose message starts
// with the script's name (it is located), never a crash, a hang, a leak or another exception.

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
const strata::script::FunctionRegistry& fuzzFunctions() {
    using namespace strata::script;
    static const FunctionRegistry registry = [] {
        FunctionRegistry r;
        const TypeSet str = bit(Type::String);
        FunctionSpec load{"load", "files", {param("path", str, "file"),
                                            option("var", str, Value(), "", "variable"),
                                            option("legend", str, Value(), "", "legend")},
                          bit(Type::Stacks), "", "", {}};
        FunctionSpec save{"save", "files",
                          {param("value", kAnyValue, "value"), param("path", str, "file")},
                          bit(Type::Nothing), "", "", {}};
        r.add(load);
        r.add(save);
        for (const auto& f : operatorFunctions().functions()) r.add(f);
        return r;
    }();
    return registry;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        auto program = strata::script::parseScript(text, "fuzz.sma");
        std::map<std::string, strata::script::Value> vars{
            {"out", strata::script::parseSetValue("results")},
            {"n", strata::script::parseSetValue("3")}};
        strata::script::checkProgram(program, fuzzFunctions(),
                                     strata::script::typesOf(vars));
    } catch (const strata::ParseError& e) {
        if (std::string_view(e.what()).substr(0, 8) != "fuzz.sma")
            __builtin_trap();
    }
    return 0;
}
