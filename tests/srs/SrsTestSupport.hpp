#pragma once
/// @file SrsTestSupport.hpp
/// @brief Tolerances (with units) and angle helpers shared by the srs tests.

#include <cmath>
#include <string>

namespace strata::srs::test {

/// Round-trip and reference tolerance for lengths (metres): 1 mm.
inline constexpr double kTolM = 1e-3;
/// Round-trip tolerance for angles (degrees): 1e-9 deg, about 0.1 mm on the ground.
inline constexpr double kTolDeg = 1e-9;
/// Tolerance for values that are exact in closed form (metres), e.g. (0, 0, 0) -> (a, 0, 0).
inline constexpr double kTolExactM = 1e-9;
/// WGS 84 semi-major axis (metres).
inline constexpr double kA = 6378137.0;
/// WGS 84 flattening.
inline constexpr double kF = 1.0 / 298.257223563;

/// Difference of two longitudes reduced to [-180, 180] degrees, so 180 and -180 are equal.
inline double lonDiffDeg(double a, double b) { return std::remainder(a - b, 360.0); }

/// Whether `text` contains `part`.
inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace strata::srs::test
