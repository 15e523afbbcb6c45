#include "ReadNotes.hpp"

#include <ostream>

namespace strata::cli {

std::map<std::string, std::size_t> countReadNotes(const std::vector<field::ReadNote>& notes) {
    std::map<std::string, std::size_t> counts;
    for (const auto& n : notes)
        ++counts[field::readNoteKindName(n.kind)];
    return counts;
}

void printReadNotes(const std::vector<field::ReadNote>& notes, const Streams& s) {
    std::map<field::ReadNoteKind, std::size_t> shown;
    std::size_t repairs = 0;
    for (const auto& n : notes) {
        const bool repair = field::isRepair(n.kind);
        repairs += repair ? 1 : 0;
        // Snapped rounding noise is one summary line already; it needs no warning.
        const char* level = repair && n.kind != field::ReadNoteKind::DepthNoise ? "warning"
                                                                                : "note";
        if (++shown[n.kind] > kNotesPerKind)
            continue;
        s.err << "strata convert: " << level << ": " << n.source << ": " << n.message << "\n";
    }
    if (notes.empty())
        return;
    std::string summary;
    for (const auto& [kind, count] : shown) {
        summary += (summary.empty() ? "" : ", ") + std::to_string(count) + " " +
                   field::readNoteKindName(kind);
        if (count > kNotesPerKind)
            summary += " (" + std::to_string(count - kNotesPerKind) + " not shown)";
    }
    s.err << "strata convert: read " << notes.size() << " note(s): " << summary
          << (repairs ? "; --strict refuses repairs" : "") << "\n";
}

} // namespace strata::cli
