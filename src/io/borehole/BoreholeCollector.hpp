#pragma once
// Private to io/borehole: the checks every borehole reader shares (unique ids, depth
// ranges, vertical holes, overlaps, unit names) and the assembly of a BoreholeSet.

#include "strata/field/BoreholeLog.hpp"
#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/io/borehole/UnitLegend.hpp"

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace strata::io::detail {

/// Metres per international foot.
inline constexpr double kMetresPerFoot = 0.3048;

/// Depths closer than this are the same depth (metres): logs give centimetres, and feet
/// conversions leave rounding noise far below it.
inline constexpr double kDepthTolM = 1e-6;

/// Collects collars and intervals in any order and assembles a checked BoreholeSet.
class BoreholeCollector {
  public:
    /// Start a set in this SRS; `strict` makes every repair note a ParseError; depths within
    /// `toleranceM` metres are snapped (rounding noise).
    explicit BoreholeCollector(std::string srs, bool strict = false, double toleranceM = 0.001)
        : m_strict(strict), m_toleranceM(toleranceM) {
        m_set.srs = std::move(srs);
    }
    /// Start a set with the strictness and tolerance of the read options.
    BoreholeCollector(std::string srs, const BoreholeReadOptions& o)
        : BoreholeCollector(std::move(srs), o.strict, o.depthToleranceM) {}
    /// Leave a hole out (its intervals too) with a note "borehole '<id>' <why>: left out".
    void dropHole(const std::string& holeId, field::ReadNoteKind kind, const std::string& source,
                  const std::string& why);
    /// Record a repair or assumption; a repair under strict reading throws ParseError
    /// "<source>: <message> (strict reading refuses repairs)".
    void note(field::ReadNoteKind kind, const std::string& hole, const std::string& source,
              const std::string& message);
    /// Replace the SRS (known only after all rows were read).
    void setSrs(std::string srs) { m_set.srs = std::move(srs); }

    /// Add a hole (its `source` is "file:line"); ParseError if its id was already added.
    void addCollar(field::Borehole hole);
    /// True if a collar with this id was added.
    bool hasCollar(const std::string& id) const { return m_index.contains(id); }
    /// The collar with this id (must exist).
    const field::Borehole& collar(const std::string& id) const;
    /// Add an interval of a hole (depths in metres, `source` "file:line"); ParseError for a
    /// depth that is not finite (signs and order are repaired per hole by finish()). The hole
    /// must be added before finish().
    void addInterval(const std::string& holeId, field::LogInterval interval);
    /// Give a unit code a name, unless it already has one (the first name wins).
    void nameUnit(const std::string& code, const std::string& name);

    /// Attach intervals to holes, check their depths (checkDepths), sort them, repair overlaps
    /// and duplicates (see repairLog),
    /// and name the units used (the legends first, then the names given, else the code).
    /// Intervals of a hole without a collar are left out with a note naming `collarFile`.
    field::BoreholeSet finish(const std::vector<UnitLegend>& legends,
                              const std::string& collarFile);

  private:
    /// Negate a log written with negative depths; leave out intervals above the collar or
    /// upside down (each a BadDepth note).
    void checkDepths(const std::string& holeId, std::vector<field::LogInterval>& log);
    /// Sort a hole's log and apply the repair rules (noise, duplicates, overlaps, gaps).
    void repairLog(const std::string& holeId, std::vector<field::LogInterval>& log);

    bool m_strict = false;
    double m_toleranceM = 0.001;
    std::size_t m_snapped = 0;
    std::set<std::string> m_dropped;
    field::BoreholeSet m_set;
    std::map<std::string, std::size_t> m_index;
    std::map<std::string, std::vector<field::LogInterval>> m_intervals;
    std::vector<std::string> m_intervalOrder; // hole ids in first-seen order, for messages
    std::map<std::string, std::string> m_names;
};

/// Read the legend CSVs of the options.
std::vector<UnitLegend> readLegends(const std::vector<std::filesystem::path>& paths);

} // namespace strata::io::detail
