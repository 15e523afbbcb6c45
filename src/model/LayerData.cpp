#include "LayerData.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace strata::model::detail {

namespace {
using field::Borehole;
using field::BoreholeSet;

std::string holeName(const Borehole& h) {
    return "borehole " + h.id + (h.source.empty() ? "" : " (" + h.source + ")");
}

// Shortest round-trip form, locale-independent: 538590, 10000000.25, 0.3.
std::string metres(double v) { return shortestDecimal(v); }

std::string range(const field::LogInterval& iv) {
    return metres(iv.topDepthM) + "-" + metres(iv.baseDepthM) + " m" +
           (iv.source.empty() ? "" : " (" + iv.source + ")");
}

void checkHole(const Borehole& h) {
    if (!std::isfinite(h.x) || !std::isfinite(h.y) || !std::isfinite(h.collarZ))
        throw ValueError(holeName(h) + ": collar (" + metres(h.x) + ", " + metres(h.y) + ", " +
                         metres(h.collarZ) + ") is not finite");
    std::vector<const field::LogInterval*> ivs;
    for (const auto& iv : h.intervals) {
        if (!std::isfinite(iv.topDepthM) || !std::isfinite(iv.baseDepthM) || iv.topDepthM < 0.0 ||
            iv.baseDepthM < iv.topDepthM)
            throw ValueError(holeName(h) + ": interval " + range(iv) +
                             " is not a depth range below the collar (need 0 <= top <= base, "
                             "metres)");
        ivs.push_back(&iv);
    }
    std::stable_sort(ivs.begin(), ivs.end(), [](auto* a, auto* b) {
        return a->topDepthM < b->topDepthM ||
               (a->topDepthM == b->topDepthM && a->baseDepthM < b->baseDepthM);
    });
    for (std::size_t k = 1; k < ivs.size(); ++k)
        if (ivs[k]->topDepthM < ivs[k - 1]->baseDepthM)
            throw ValueError(holeName(h) + ": intervals " + range(*ivs[k - 1]) + " and " +
                             range(*ivs[k]) + " overlap; each depth must belong to one interval");
}

double totalDepth(const Borehole& h) {
    double d = 0.0;
    for (const auto& iv : h.intervals)
        d = std::max(d, iv.baseDepthM);
    return d;
}

bool sameLog(const Borehole& a, const Borehole& b) {
    if (a.intervals.size() != b.intervals.size() || std::abs(a.collarZ - b.collarZ) > 1e-6)
        return false;
    for (std::size_t k = 0; k < a.intervals.size(); ++k) {
        const auto &p = a.intervals[k], &q = b.intervals[k];
        if (p.unit != q.unit || std::abs(p.topDepthM - q.topDepthM) > 1e-6 ||
            std::abs(p.baseDepthM - q.baseDepthM) > 1e-6)
            return false;
    }
    return true;
}

// Materials: the column's units first (ids 1.. in column order), then every other code the set
// names or logs, by code.
void buildMaterials(const BoreholeSet& set, PreparedData& d) {
    auto material = [&](const std::string& code) {
        auto it = set.units.find(code);
        Material m = it != set.units.end() ? it->second : Material{};
        if (m.code.empty())
            m.code = code;
        if (m.name.empty())
            m.name = code;
        return m;
    };
    for (const auto& code : d.column.units) {
        auto id = d.materials.add(material(code));
        d.unitMaterial.push_back(id);
        d.codeMaterial[code] = id;
    }
    std::set<std::string> rest;
    for (const auto& [code, m] : set.units)
        rest.insert(code);
    for (const auto& h : set.holes)
        for (const auto& iv : h.intervals)
            if (!iv.unit.empty())
                rest.insert(iv.unit);
    for (const auto& code : rest)
        if (!d.codeMaterial.count(code))
            d.codeMaterial[code] = d.materials.add(material(code));
}

// The deepest log of each cell (or position) wins; the others leave the model with a warning.
void applySameCellRule(std::vector<PreparedHole>& holes, const Grid2D& grid,
                       std::vector<ModelWarning>& warnings) {
    std::map<std::pair<double, double>, std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < holes.size(); ++k) {
        const auto& h = holes[k];
        auto key = h.cell ? std::pair<double, double>{double(*h.cell), -INFINITY}
                          : std::pair<double, double>{h.hole->x, h.hole->y};
        groups[key].push_back(k);
    }
    std::vector<bool> dropped(holes.size(), false);
    for (const auto& [key, members] : groups) {
        if (members.size() < 2)
            continue;
        auto win = members.front();
        for (auto k : members) {
            const auto &a = holes[k], &b = holes[win];
            if (a.totalDepthM > b.totalDepthM ||
                (a.totalDepthM == b.totalDepthM &&
                 a.hole->intervals.size() > b.hole->intervals.size()))
                win = k;
        }
        const auto& w = holes[win];
        for (auto k : members) {
            if (k == win)
                continue;
            dropped[k] = true;
            const auto& l = holes[k];
            std::string where =
                w.cell ? "grid cell (" + std::to_string(grid.cellIndex(*w.cell).i) + ", " +
                             std::to_string(grid.cellIndex(*w.cell).j) + ")"
                       : "position (" + metres(w.hole->x) + ", " + metres(w.hole->y) + ")";
            std::string msg = holeName(*w.hole) + " and " + holeName(*l.hole) + " share " + where;
            if (sameLog(*w.hole, *l.hole))
                msg += " with the same log; " + l.hole->id + " is left out as a duplicate";
            else
                msg += " with different logs; the deeper one, " + w.hole->id + " (" +
                       metres(w.totalDepthM) + " m against " + metres(l.totalDepthM) +
                       " m), is kept and " + l.hole->id + " is left out of the model";
            warnings.push_back({WarningKind::SameCell, {w.hole->id, l.hole->id}, {}, msg});
        }
    }
    std::vector<PreparedHole> kept;
    for (std::size_t k = 0; k < holes.size(); ++k)
        if (!dropped[k])
            kept.push_back(std::move(holes[k]));
    holes = std::move(kept);
}
} // namespace

PreparedData prepare(const BoreholeSet& set, const LayerCakeOptions& options) {
    if (set.holes.empty())
        throw ValueError("layer-cake model: the borehole set is empty");
    for (const auto& h : set.holes)
        checkHole(h);
    PreparedData d;
    d.column = inferColumn(set, options.column, d.warnings);
    if (options.grid) {
        d.grid = *options.grid;
        d.grid.validate();
    } else {
        d.grid =
            gridForBoreholes(set, options.cellSizeM, options.marginM.value_or(options.cellSizeM));
    }
    std::vector<std::string> outside;
    for (const auto& h : set.holes) {
        PreparedHole p;
        p.hole = &h;
        p.rel = {h.x - d.grid.x0, h.y - d.grid.y0};
        if (auto c = d.grid.cellAt(h.x, h.y))
            p.cell = d.grid.cellNumber(*c);
        else
            outside.push_back(h.id);
        p.picks = pickHole(h, d.column.units);
        p.totalDepthM = totalDepth(h);
        d.holes.push_back(std::move(p));
    }
    if (!outside.empty()) {
        std::string list;
        for (const auto& id : outside)
            list += (list.empty() ? "" : ", ") + id;
        d.warnings.push_back({WarningKind::OutsideGrid,
                              outside,
                              {},
                              std::to_string(outside.size()) + " borehole(s) outside the grid (" +
                                  list + ") inform the interpolation but have no cell"});
    }
    applySameCellRule(d.holes, d.grid, d.warnings);
    std::int32_t deepest = -1;
    double base = INFINITY;
    for (const auto& p : d.holes) {
        deepest = std::max(deepest, p.picks.deepestUnit);
        base = std::min(base, p.hole->collarZ - p.totalDepthM);
    }
    if (deepest < 0)
        throw ValueError("layer-cake model: no borehole logs a unit of the stratigraphic column");
    d.cakeUnits = std::size_t(deepest) + 1;
    d.zBase = options.zBaseM.value_or(base);
    if (!std::isfinite(d.zBase))
        throw ValueError("layer-cake model: base " + metres(d.zBase) + " m is not finite");
    buildMaterials(set, d);
    return d;
}

VariableData topData(const PreparedData& data) {
    VariableData v;
    v.name = "top";
    for (std::size_t k = 0; k < data.holes.size(); ++k) {
        v.points.push_back(data.holes[k].rel);
        v.values.push_back(data.holes[k].hole->collarZ);
        v.hole.push_back(std::uint32_t(k));
    }
    return v;
}

VariableData horizonData(const PreparedData& data, std::size_t unit, HorizonMethod method) {
    VariableData v;
    v.name = std::string(horizonMethodName(method)) + ":" + data.column.units[unit];
    auto collect = [&](bool lowerBounds) {
        for (std::size_t k = 0; k < data.holes.size(); ++k) {
            const auto& p = data.holes[k].picks;
            bool use = lowerBounds ? p.deepestUnit == std::int32_t(unit) : p.isKnown(unit);
            if (!use)
                continue;
            v.points.push_back(data.holes[k].rel);
            double depth = lowerBounds ? p.bottomDepthM : p.baseDepthM(unit);
            const auto& collar = data.holes[k].hole->collarZ;
            v.values.push_back(method == HorizonMethod::Thickness ? p.thicknessM[unit]
                               : method == HorizonMethod::Depth   ? depth
                                                                  : collar - depth);
            v.hole.push_back(std::uint32_t(k));
        }
    };
    collect(false);
    if (v.points.empty()) {
        collect(true);
        v.isLowerBound = !v.points.empty();
    }
    return v;
}

} // namespace strata::model::detail
