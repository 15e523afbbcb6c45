#include "strata/model/HolePicks.hpp"

#include <algorithm>
#include <map>

namespace strata::model {

double HolePicks::baseDepthM(std::size_t k) const {
    double d = 0.0;
    for (std::size_t j = 0; j <= k && j < thicknessM.size(); ++j)
        d += thicknessM[j];
    return d;
}

HolePicks pickHole(const field::Borehole& hole, const std::vector<std::string>& column) {
    std::map<std::string, std::int32_t> index;
    for (std::size_t k = 0; k < column.size(); ++k)
        index[column[k]] = std::int32_t(k);
    struct Seg {
        double top, base;
        std::int32_t unit;
    };
    std::vector<Seg> segs;
    for (const auto& iv : hole.intervals) {
        auto it = index.find(iv.unit);
        if (it != index.end() && iv.baseDepthM > iv.topDepthM)
            segs.push_back({iv.topDepthM, iv.baseDepthM, it->second});
    }
    std::sort(segs.begin(), segs.end(), [](const Seg& a, const Seg& b) { return a.top < b.top; });
    HolePicks p;
    if (segs.empty())
        return p;
    segs.front().top = 0.0;
    for (std::size_t s = 0; s + 1 < segs.size(); ++s)
        if (segs[s].base < segs[s + 1].top) {
            double mid = 0.5 * (segs[s].base + segs[s + 1].top);
            segs[s].base = mid;
            segs[s + 1].top = mid;
        }
    for (const auto& s : segs)
        p.deepestUnit = std::max(p.deepestUnit, s.unit);
    p.thicknessM.assign(std::size_t(p.deepestUnit) + 1, 0.0);
    for (const auto& s : segs)
        p.thicknessM[std::size_t(s.unit)] += s.base - s.top;
    p.bottomDepthM = segs.back().base;
    return p;
}

} // namespace strata::model
