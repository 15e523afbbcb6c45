#pragma once
/// @file Interpreter.hpp
/// @brief Running a checked script: statements in order, variables in a map.

#include "strata/script/Ast.hpp"
#include "strata/script/Functions.hpp"
#include "strata/script/Value.hpp"
#include "strata/util/Progress.hpp"

#include <iosfwd>
#include <map>
#include <string>
#include <string_view>

namespace strata::script {

/// A --set NAME=VALUE value: a number if the whole text reads as one, else the text.
Value parseSetValue(std::string_view text);

/// The types of predefined values, for checkProgram.
std::map<std::string, TypeSet> typesOf(const std::map<std::string, Value>& values);

/// How a script runs.
struct RunOptions {
    std::ostream* out = nullptr; ///< where print() writes (null: nowhere)
    ProgressFn progress;         ///< progress of long operators (may be empty)
    unsigned threads = 0;        ///< threads for operators, 0 = all cores
    ReadScope readScope;         ///< around every input file load reads (may be empty)
};

/// Run every statement of `program` (already checked) with `predefined` variables; returns
/// the variables at the end. Errors of a call are rethrown as the same Error type with
/// "file:line:column: function: " in front unless they carry a script location already.
std::map<std::string, Value> runProgram(const Program& program, const FunctionRegistry& registry,
                                        std::map<std::string, Value> predefined,
                                        const RunOptions& options);

} // namespace strata::script
