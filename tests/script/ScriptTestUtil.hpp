#pragma once
// Running script text in tests: parse, check and run with predefined variables.

#include "strata/core/VoxelConversion.hpp"
#include "strata/script/Checker.hpp"
#include "strata/script/Functions.hpp"
#include "strata/script/Interpreter.hpp"
#include "strata/script/Parser.hpp"
#include "support/SyntheticModel.hpp"

#include <map>
#include <sstream>
#include <string>

namespace strata::test {

/// Variables of a test script.
using Vars = std::map<std::string, script::Value>;

/// A small synthetic layered model (4 x 3 cells, 10 voxels high, materials "1".."8").
inline StackGrid smallModel() {
    LayeredSpec spec;
    spec.nx = 4, spec.ny = 3, spec.nz = 10;
    return buildStacks(makeLayeredVolume(spec));
}

/// Variables holding the small model as `m`.
inline Vars modelVars() { return {{"m", script::Value::stacks(smallModel())}}; }

/// What a script run produced.
struct ScriptRun {
    Vars vars;          ///< variables at the end
    std::string output; ///< what print() wrote
};

/// Parse, check and run `text` (named "t.sma") with `vars` predefined.
inline ScriptRun runText(const std::string& text, Vars vars = {}, unsigned threads = 0) {
    auto program = script::parseScript(text, "t.sma");
    const auto& reg = script::standardFunctions();
    script::checkProgram(program, reg, script::typesOf(vars));
    std::ostringstream out;
    script::RunOptions o;
    o.out = &out;
    o.threads = threads;
    ScriptRun r;
    r.vars = script::runProgram(program, reg, std::move(vars), o);
    r.output = out.str();
    return r;
}

/// The message of the error that parsing, checking or running `text` throws, or "" if none.
inline std::string scriptError(const std::string& text, Vars vars = {}) {
    try {
        runText(text, std::move(vars));
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

/// The message of the error that checking `text` throws (without running), or "".
inline std::string checkError(const std::string& text, Vars vars = {}) {
    try {
        auto program = script::parseScript(text, "t.sma");
        script::checkProgram(program, script::standardFunctions(), script::typesOf(vars));
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

} // namespace strata::test
