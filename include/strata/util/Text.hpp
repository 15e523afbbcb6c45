#pragma once
/// @file Text.hpp
/// @brief Small, locale-independent text helpers shared by the readers and writers.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// `text` with ASCII letters A-Z lower-cased and every other byte unchanged (UTF-8 safe,
/// whatever the C locale says).
std::string asciiLower(std::string_view text);

/// The text without leading and trailing blanks (spaces and tabs).
std::string trimBlanks(std::string_view text);

/// The shortest decimal form that reads back as exactly `value` ("538590", "0.1", "1e+20",
/// "nan", "inf"), in fixed notation from 1e-4 to 1e15 ("100000", not "1e+05"), independent
/// of the locale: for messages and text formats.
std::string shortestDecimal(double value);

/// The shortest decimal form that reads back as exactly the float `value` ("0.3" for 0.3f,
/// not the digits of its double widening): for stored heights in messages.
std::string shortestDecimal(float value);

/// Levenshtein distance between two byte strings (insertions, deletions, substitutions).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by editDistance (ASCII case ignored), if it is close
/// enough to be the likely intended one (at most a third of the word's length, and at least
/// 1 edit allowed); ties go to the earlier candidate. For "did you mean" suggestions.
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

} // namespace strata
