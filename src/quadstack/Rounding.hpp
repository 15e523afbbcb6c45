#pragma once
// Private to quadstack: std::llround without the library call, for the per-height loops of
// the build and the heightfield codec.

#include <cmath>
#include <cstdint>

namespace strata::quadstack {

/// std::llround(q) (halves away from zero), exactly: below 2^52 truncation and the fraction
/// q - trunc(q) are exact; larger or non-finite values go to std::llround.
inline std::int64_t roundHalfAway(double q) {
    if (!(std::fabs(q) < 0x1p52)) return std::llround(q);
    const auto i = static_cast<std::int64_t>(q);
    const double f = q - double(i);
    return f >= 0.5 ? i + 1 : f <= -0.5 ? i - 1 : i;
}

} // namespace strata::quadstack
