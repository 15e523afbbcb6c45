#pragma once
/// @file Checker.hpp
/// @brief The static check of a whole script before anything runs: unknown functions,
/// variables and named arguments (with the nearest name), missing or surplus arguments, and
/// type errors (a point field where stacks are needed, a string where a number is).

#include "strata/script/Ast.hpp"
#include "strata/script/Functions.hpp"
#include "strata/script/Value.hpp"

#include <map>
#include <string>

namespace strata::script {

/// The single-letter names a rule binds to its operands' materials: a, b, c, ... (up to 26).
std::string ruleOperandName(std::size_t index);

/// Check `program` against `registry`, with `predefined` variables (from --set) of the given
/// types. Returns every variable's type after the last statement (a set when it depends on a
/// branch). Throws ParseError "file:line:column: problem; expected ..." at the first problem.
std::map<std::string, TypeSet> checkProgram(const Program& program,
                                            const FunctionRegistry& registry,
                                            const std::map<std::string, TypeSet>& predefined);

} // namespace strata::script
