#pragma once
// CLI11 validators for numeric options whose failure messages a user can read ("must be > 0,
// got 0"; CLI11's own PositiveNumber prints the whole range up to DBL_MAX).

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace strata::cli {

/// A finite number above `lowest` (strictly if `strict`), with a message naming the bound.
inline CLI::Validator numberAbove(double lowest, bool strict) {
    const std::string bound = (strict ? "> " : ">= ") + CLI::detail::to_string(lowest);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double v = 0.0;
            std::size_t used = 0;
            try {
                v = std::stod(text, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != text.size() || text.empty() || !std::isfinite(v))
                return "must be a number " + bound + ", got '" + text + "'";
            if (strict ? !(v > lowest) : !(v >= lowest))
                return "must be " + bound + ", got " + text;
            return {};
        },
        "NUMBER " + bound);
}

/// A finite number > 0.
inline CLI::Validator positiveNumber() { return numberAbove(0.0, true); }

/// A finite number >= 0.
inline CLI::Validator nonNegativeNumber() { return numberAbove(0.0, false); }

} // namespace strata::cli
