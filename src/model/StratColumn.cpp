#include "strata/model/StratColumn.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

namespace strata::model {

namespace {
using field::Borehole;
using field::BoreholeSet;

// The hole's units top to bottom with consecutive repeats merged; unknown and zero-thickness
// intervals are skipped (they say nothing about order).
std::vector<std::string> runsOf(const Borehole& hole) {
    std::vector<const field::LogInterval*> sorted;
    for (const auto& iv : hole.intervals)
        if (!iv.unit.empty() && iv.baseDepthM > iv.topDepthM)
            sorted.push_back(&iv);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](auto* a, auto* b) { return a->topDepthM < b->topDepthM; });
    std::vector<std::string> runs;
    for (auto* iv : sorted)
        if (runs.empty() || runs.back() != iv->unit)
            runs.push_back(iv->unit);
    return runs;
}

// Order of the units by thickness-weighted mean elevation, highest first: the tie-break of
// the exact search and the start of the heuristic.
std::vector<std::size_t> elevationOrder(const BoreholeSet& set, const PrecedenceCounts& pc) {
    std::map<std::string, std::pair<double, double>> sum; // code -> (sum w z, sum w)
    for (const auto& h : set.holes)
        for (const auto& iv : h.intervals) {
            if (iv.unit.empty())
                continue;
            double w = std::max(iv.baseDepthM - iv.topDepthM, 1e-3);
            auto& s = sum[iv.unit];
            s.first += w * (h.collarZ - 0.5 * (iv.topDepthM + iv.baseDepthM));
            s.second += w;
        }
    std::vector<std::size_t> order(pc.units.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::vector<double> z(pc.units.size());
    for (std::size_t u = 0; u < z.size(); ++u) {
        auto& s = sum[pc.units[u]];
        z[u] = s.first / s.second;
    }
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return z[a] > z[b]; });
    return order;
}

// Exact minimum by dynamic programming over the set S of units already placed above:
// best[S] = min over u not in S of (cost of putting u under all of S) + best[S + u].
// Reconstruction takes the lowest index achieving the minimum, i.e. the order closest to the
// index order (which is the mean-elevation order).
std::vector<std::size_t> exactOrder(const std::vector<std::vector<std::uint64_t>>& w) {
    auto n = w.size();
    std::uint32_t full = (1u << n) - 1u;
    std::vector<std::uint64_t> best(std::size_t(full) + 1, 0);
    auto below = [&](std::size_t u, std::uint32_t s) { // pairs with u logged above a in S
        std::uint64_t c = 0;
        for (std::uint32_t r = s; r; r &= r - 1)
            c += w[u][std::size_t(__builtin_ctz(r))];
        return c;
    };
    for (std::uint32_t s = full; s-- > 0;) {
        std::uint64_t m = UINT64_MAX;
        for (std::size_t u = 0; u < n; ++u)
            if (!(s >> u & 1u))
                m = std::min(m, below(u, s) + best[s | (1u << u)]);
        best[s] = m;
    }
    std::vector<std::size_t> order;
    std::uint32_t s = 0;
    while (s != full) {
        for (std::size_t u = 0; u < n; ++u)
            if (!(s >> u & 1u) && below(u, s) + best[s | (1u << u)] == best[s]) {
                order.push_back(u);
                s |= 1u << u;
                break;
            }
    }
    return order;
}

// Local search: move single units to their best position while that lowers the cost.
std::vector<std::size_t> heuristicOrder(const std::vector<std::vector<std::uint64_t>>& w) {
    auto n = w.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (int pass = 0; pass < 1000; ++pass) {
        bool improved = false;
        for (std::size_t p = 0; p < n; ++p) {
            auto u = order[p];
            std::vector<std::size_t> rest(order);
            rest.erase(rest.begin() + std::ptrdiff_t(p));
            // Cost of u's pairs with u at insertion position q of `rest`.
            std::int64_t c = 0;
            for (auto v : rest)
                c += std::int64_t(w[v][u]);
            std::int64_t bestC = INT64_MAX, current = 0;
            std::size_t bestQ = 0;
            for (std::size_t q = 0; q <= rest.size(); ++q) {
                if (q == p)
                    current = c;
                if (c < bestC)
                    bestC = c, bestQ = q;
                if (q < rest.size())
                    c += std::int64_t(w[u][rest[q]]) - std::int64_t(w[rest[q]][u]);
            }
            if (bestC < current) {
                rest.insert(rest.begin() + std::ptrdiff_t(bestQ), u);
                order = std::move(rest);
                improved = true;
            }
        }
        if (!improved)
            break;
    }
    return order;
}

std::string joinUnits(const std::set<std::string>& units) {
    std::string s;
    for (const auto& u : units)
        s += (s.empty() ? "" : ", ") + u;
    return s;
}

// One warning per hole whose runs put two units in the opposite order of the column.
void contradictionWarnings(const BoreholeSet& set, const std::vector<std::string>& column,
                           std::vector<ModelWarning>& out) {
    std::map<std::string, std::size_t> pos;
    for (std::size_t k = 0; k < column.size(); ++k)
        pos[column[k]] = k;
    for (const auto& h : set.holes) {
        auto runs = runsOf(h);
        std::set<std::pair<std::string, std::string>> pairs; // (logged above, logged below)
        for (std::size_t i = 0; i < runs.size(); ++i)
            for (std::size_t j = i + 1; j < runs.size(); ++j) {
                auto a = pos.find(runs[i]), b = pos.find(runs[j]);
                if (a != pos.end() && b != pos.end() && a->second > b->second)
                    pairs.emplace(runs[i], runs[j]);
            }
        if (pairs.empty())
            continue;
        ModelWarning w{WarningKind::OrderContradiction, {h.id}, {}, {}};
        std::set<std::string> units;
        std::string text;
        for (const auto& [a, b] : pairs) {
            units.insert(a), units.insert(b);
            text += (text.empty() ? "" : "; ") + a + " above " + b;
        }
        w.units.assign(units.begin(), units.end());
        w.message = "borehole " + h.id + (h.source.empty() ? "" : " (" + h.source + ")") +
                    " logs " + text +
                    ", against the stratigraphic column; the layer-cake model "
                    "follows the column there (the borehole's own cell keeps its log)";
        out.push_back(std::move(w));
    }
}

void unitsNotInColumn(const BoreholeSet& set, const std::vector<std::string>& column,
                      std::vector<ModelWarning>& out) {
    std::set<std::string> known(column.begin(), column.end());
    for (const auto& h : set.holes) {
        std::set<std::string> missing;
        for (const auto& iv : h.intervals)
            if (!iv.unit.empty() && !known.count(iv.unit))
                missing.insert(iv.unit);
        if (missing.empty())
            continue;
        out.push_back({WarningKind::UnitNotInColumn,
                       {h.id},
                       {missing.begin(), missing.end()},
                       "borehole " + h.id + (h.source.empty() ? "" : " (" + h.source + ")") +
                           " logs unit(s) " + joinUnits(missing) +
                           " that the stratigraphic column lacks; they are kept in the "
                           "borehole's own cell and left out of the layer-cake model"});
    }
}

void throwIfStrict(const std::vector<ModelWarning>& found, std::size_t first) {
    if (found.size() == first)
        return;
    std::string msg = "strict stratigraphic order: ";
    std::size_t shown = 0;
    for (auto k = first; k < found.size() && shown < 5; ++k, ++shown)
        msg += (shown ? " | " : "") + found[k].message;
    if (found.size() - first > shown)
        msg += " | and " + std::to_string(found.size() - first - shown) + " more borehole(s)";
    throw ValueError(msg + "; fix the logs or the column, or build without strict order");
}
} // namespace

PrecedenceCounts precedenceCounts(const BoreholeSet& set) {
    std::set<std::string> codes;
    for (const auto& h : set.holes)
        for (const auto& iv : h.intervals)
            if (!iv.unit.empty())
                codes.insert(iv.unit);
    PrecedenceCounts pc;
    pc.units.assign(codes.begin(), codes.end());
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < pc.units.size(); ++k)
        index[pc.units[k]] = k;
    pc.counts.assign(pc.units.size(), std::vector<std::uint64_t>(pc.units.size(), 0));
    for (const auto& h : set.holes) {
        auto runs = runsOf(h);
        for (std::size_t i = 0; i < runs.size(); ++i)
            for (std::size_t j = i + 1; j < runs.size(); ++j)
                if (runs[i] != runs[j])
                    ++pc.counts[index[runs[i]]][index[runs[j]]];
    }
    return pc;
}

std::uint64_t orderCost(const PrecedenceCounts& pc, const std::vector<std::string>& units) {
    std::map<std::string, std::size_t> pos;
    for (std::size_t k = 0; k < units.size(); ++k)
        pos[units[k]] = k;
    std::uint64_t cost = 0;
    for (std::size_t a = 0; a < pc.units.size(); ++a)
        for (std::size_t b = 0; b < pc.units.size(); ++b) {
            auto pa = pos.find(pc.units[a]), pb = pos.find(pc.units[b]);
            if (pa != pos.end() && pb != pos.end() && pa->second > pb->second)
                cost += pc.counts[a][b];
        }
    return cost;
}

StratColumn inferColumn(const BoreholeSet& set, const ColumnOptions& options,
                        std::vector<ModelWarning>& warnings) {
    auto pc = precedenceCounts(set);
    StratColumn column;
    std::size_t first = warnings.size();
    if (options.units) {
        std::set<std::string> seen;
        for (const auto& u : *options.units) {
            if (u.empty())
                throw ValueError("stratigraphic column: empty unit code");
            if (!seen.insert(u).second)
                throw ValueError("stratigraphic column: unit " + u + " is listed twice");
        }
        column.units = *options.units;
        unitsNotInColumn(set, column.units, warnings);
    } else {
        auto start = elevationOrder(set, pc);
        std::vector<std::vector<std::uint64_t>> w(start.size(),
                                                  std::vector<std::uint64_t>(start.size()));
        for (std::size_t a = 0; a < start.size(); ++a)
            for (std::size_t b = 0; b < start.size(); ++b)
                w[a][b] = pc.counts[start[a]][start[b]];
        auto limit = std::min<std::uint32_t>(options.exactUnitLimit, 20);
        column.isExact = start.size() <= limit;
        auto order = column.isExact ? exactOrder(w) : heuristicOrder(w);
        for (auto k : order)
            column.units.push_back(pc.units[start[k]]);
    }
    column.contradictions = orderCost(pc, column.units);
    contradictionWarnings(set, column.units, warnings);
    if (options.strictOrder)
        throwIfStrict(warnings, first);
    return column;
}

} // namespace strata::model
