#include "io/borehole/BoreholeCollector.hpp"

#include "io/borehole/TextTable.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace strata::io::detail {

void checkVertical(double valueDeg, Orientation kind, const char* column, double toleranceDeg,
                   const std::string& holeId, const std::string& where) {
    const double a = std::fabs(valueDeg);
    const bool fromHorizontal = std::fabs(a - 90.0) <= toleranceDeg;
    const bool fromVertical = kind == Orientation::Inclination && a <= toleranceDeg;
    if (fromHorizontal || fromVertical)
        return;
    const char* vertical = kind == Orientation::Inclination
                               ? "0 (from vertical) or +-90 (from horizontal)"
                               : "+-90 (from horizontal)";
    throw ParseError(where + ": borehole '" + holeId + "' is inclined (" + column + " = " +
                     fmt(valueDeg) + " degrees); only vertical holes are supported (" + column +
                     " " + vertical + ", within " + fmt(toleranceDeg) +
                     " degrees): desurvey inclined holes into x, y, z first");
}

void BoreholeCollector::note(field::ReadNoteKind kind, const std::string& hole,
                             const std::string& source, const std::string& message) {
    if (m_strict && field::isRepair(kind))
        throw ParseError(source + ": " + message + " (--strict refuses repairs)");
    m_set.notes.push_back({kind, hole, source, message});
}

void BoreholeCollector::addCollar(field::Borehole hole) {
    if (auto it = m_index.find(hole.id); it != m_index.end())
        throw ParseError(hole.source + ": borehole '" + hole.id + "' is already defined at " +
                         m_set.holes[it->second].source);
    m_index.emplace(hole.id, m_set.holes.size());
    m_set.holes.push_back(std::move(hole));
}

const field::Borehole& BoreholeCollector::collar(const std::string& id) const {
    return m_set.holes.at(m_index.at(id));
}

void BoreholeCollector::addInterval(const std::string& holeId, field::LogInterval interval) {
    const auto& s = interval.source;
    if (interval.topDepthM < -kDepthTolM)
        throw ParseError(s + ": borehole '" + holeId + "': top depth " + fmt(interval.topDepthM) +
                         " m is above the collar; depths are measured downward from the "
                         "collar and must be >= 0");
    if (interval.baseDepthM < interval.topDepthM - kDepthTolM)
        throw ParseError(s + ": borehole '" + holeId + "': base depth " + fmt(interval.baseDepthM) +
                         " m is above the top depth " + fmt(interval.topDepthM) + " m");
    interval.topDepthM = std::max(interval.topDepthM, 0.0);
    interval.baseDepthM = std::max(interval.baseDepthM, interval.topDepthM);
    auto [it, isNew] = m_intervals.try_emplace(holeId);
    if (isNew)
        m_intervalOrder.push_back(holeId);
    it->second.push_back(std::move(interval));
}

void BoreholeCollector::nameUnit(const std::string& code, const std::string& name) {
    if (!code.empty() && !name.empty())
        m_names.try_emplace(code, name);
}

namespace {

std::string range(const field::LogInterval& v) {
    return fmt(v.topDepthM) + "-" + fmt(v.baseDepthM) + " m";
}

/// Sort top to bottom (zero-thickness intervals before the interval starting at their depth)
/// and refuse overlaps.
void sortAndCheck(const std::string& holeId, std::vector<field::LogInterval>& log) {
    std::stable_sort(log.begin(), log.end(), [](const auto& a, const auto& b) {
        if (a.topDepthM != b.topDepthM)
            return a.topDepthM < b.topDepthM;
        return a.baseDepthM < b.baseDepthM;
    });
    for (std::size_t k = 1; k < log.size(); ++k) {
        const auto& above = log[k - 1];
        const auto& here = log[k];
        if (here.topDepthM < above.baseDepthM - kDepthTolM)
            throw ParseError(here.source + ": borehole '" + holeId + "': interval " + range(here) +
                             " overlaps interval " + range(above) + " (" + above.source + ")");
    }
}

} // namespace

field::BoreholeSet BoreholeCollector::finish(const std::vector<UnitLegend>& legends,
                                             const std::string& collarFile) {
    for (const auto& id : m_intervalOrder) {
        auto& log = m_intervals[id];
        auto at = m_index.find(id);
        if (at == m_index.end())
            throw ParseError(log.front().source + ": borehole '" + id + "' has no collar in " +
                             collarFile);
        sortAndCheck(id, log);
        m_set.holes[at->second].intervals = std::move(log);
    }
    for (const auto& hole : m_set.holes) {
        for (const auto& v : hole.intervals) {
            if (v.unit.empty() || m_set.units.contains(v.unit))
                continue;
            Material m;
            m.code = v.unit;
            if (const Material* known = findUnit(legends, v.unit)) {
                m.name = known->name;
                m.colour = known->colour;
            } else if (auto n = m_names.find(v.unit); n != m_names.end()) {
                m.name = n->second;
            } else {
                m.name = v.unit;
            }
            m_set.units.emplace(v.unit, std::move(m));
        }
    }
    return std::move(m_set);
}

std::vector<UnitLegend> readLegends(const std::vector<std::filesystem::path>& paths) {
    std::vector<UnitLegend> legends;
    for (const auto& p : paths)
        legends.push_back(readUnitLegendCsv(p));
    return legends;
}

} // namespace strata::io::detail
