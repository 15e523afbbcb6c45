#pragma once
// Private to quadstack: the matching with its method forced, so that the tests can compare the
// methods on the same input (matchGstacks picks one by cost and never shows the others).

#include "strata/quadstack/GstackMatching.hpp"

namespace strata::quadstack::detail {

/// matchGstacks with `method` (Sparse, Dense or Progressive) whatever its cost; inputs with
/// nothing to search still come back Trivial. Throws ValueError like matchGstacks.
CommonMapping matchGstacksWith(std::span<const std::span<const Symbol>> sequences,
                               MatchMethod method);

} // namespace strata::quadstack::detail
