#pragma once
/// @file Format_detail.hpp
/// @brief Private: locale-independent, round-trip number text for identifiers and messages.

#include <charconv>
#include <string>

namespace strata::srs::detail {

/// Shortest text that reads back to exactly `v` ("52.1", "5000000", "-0", "1e-300", "nan"):
/// plain decimals for everyday magnitudes (a northing reads "5000000", not "5e+06"),
/// scientific notation only where plain digits would run long.
inline std::string formatNumber(double v) {
    char buf[64];
    const double mag = v < 0 ? -v : v;
    const bool plain = v == 0.0 || (mag >= 1e-4 && mag < 1e15);
    auto [end, ec] = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                           : std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}

} // namespace strata::srs::detail
