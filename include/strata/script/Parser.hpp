#pragma once
/// @file Parser.hpp
/// @brief Reading map-algebra script text into a Program. The grammar is in docs/calc.md.

#include "strata/script/Ast.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace strata::script {

/// Bounds that keep hostile input (a fuzzer, a wrong file) from exhausting stack or memory.
struct ParseLimits {
    std::size_t maxBytes = std::size_t(1) << 20; ///< largest script, bytes (1 MiB)
    std::size_t maxDepth = 200; ///< deepest syntax tree: nested brackets, calls and operators
};

/// Parse `text` (from `fileName`, used in messages) into statements. Throws ParseError
/// "file:line:column: what was found; expected what" at the first problem.
Program parseScript(std::string_view text, const std::string& fileName,
                    const ParseLimits& limits = {});

} // namespace strata::script
