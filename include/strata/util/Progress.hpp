#pragma once
/// @file Progress.hpp
/// @brief A progress callback the library calls during long work; the CLI decides how to show it.

#include <functional>
#include <string_view>

namespace strata {

/// Called with a stage name and the fraction done in [0, 1]; may be empty (no reporting).
using ProgressFn = std::function<void(std::string_view stage, double fraction)>;

/// Report progress if a callback is set.
inline void reportProgress(const ProgressFn& fn, std::string_view stage, double fraction) {
    if (fn) fn(stage, fraction);
}

} // namespace strata
