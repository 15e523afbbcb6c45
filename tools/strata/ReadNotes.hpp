#pragma once
// The repairs and assumptions of the borehole readers, as users see them: one warning per
// repair (capped per kind), every assumption once, and a one-line summary per kind.

#include "Streams.hpp"

#include "strata/field/BoreholeLog.hpp"

#include <map>
#include <string>
#include <vector>

namespace strata::cli {

/// Warning lines printed per kind before the rest are only counted.
inline constexpr std::size_t kNotesPerKind = 20;

/// Print the notes to `s.err`: "strata convert: warning: SOURCE: MESSAGE" for repairs,
/// "strata convert: note: ..." for assumptions, then "strata convert: repairs: N overlap, ...".
void printReadNotes(const std::vector<field::ReadNote>& notes, const Streams& s);

/// The number of notes of each kind, by kind name (e.g. "overlap" -> 3).
std::map<std::string, std::size_t> countReadNotes(const std::vector<field::ReadNote>& notes);

} // namespace strata::cli
