#pragma once
// Synthetic borehole sets with a known truth for the model tests and benchmarks (no gtest).

#include "strata/field/BoreholeLog.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace strata::model::test {

/// One interval for hole(): top and base depth (metres), unit code.
struct Iv {
    double top, base;
    std::string unit;
};

/// A vertical hole at (x, y) with collar z and intervals.
inline field::Borehole hole(std::string id, double x, double y, double z, std::vector<Iv> ivs) {
    field::Borehole h;
    h.id = id;
    h.x = x, h.y = y, h.collarZ = z;
    h.source = "test:" + id;
    for (auto& iv : ivs)
        h.intervals.push_back({iv.top, iv.base, iv.unit, ""});
    return h;
}

/// Known truth of the synthetic site: ground and two unit thicknesses, metres.
struct SyntheticTruth {
    double x0 = 0.0, y0 = 0.0; ///< site origin, metres
    double ground(double x, double y) const {
        return 20.0 + 0.004 * (x - x0) + 3.0 * std::sin((y - y0) / 400.0);
    }
    /// Unit A pinches out where 1.5 + 3 sin(...) < 0.
    double thicknessA(double x, double y) const {
        return std::max(0.0, 1.5 + 3.0 * std::sin((x - x0) / 350.0 + (y - y0) / 500.0));
    }
    double thicknessB(double x, double y) const {
        return 6.0 + 2.0 * std::cos((x - x0) / 600.0) * std::sin((y - y0) / 450.0);
    }
};

/// n holes scattered over a 2 km square at (x0, y0): A over B over C, each hole 4 m into C.
inline field::BoreholeSet syntheticSet(std::size_t n, std::uint64_t seed, double x0 = 500000.0,
                                       double y0 = 5700000.0, double sizeM = 2000.0) {
    SyntheticTruth t{x0, y0};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, sizeM);
    field::BoreholeSet set;
    set.srs = "EPSG:32631";
    set.units["A"] = {"sand A", "A", std::nullopt};
    set.units["B"] = {"clay B", "B", std::nullopt};
    set.units["C"] = {"chalk C", "C", std::nullopt};
    for (std::size_t k = 0; k < n; ++k) {
        double x = x0 + u(rng), y = y0 + u(rng);
        double a = t.thicknessA(x, y), b = t.thicknessB(x, y);
        std::vector<Iv> ivs;
        if (a > 0)
            ivs.push_back({0.0, a, "A"});
        ivs.push_back({a, a + b, "B"});
        ivs.push_back({a + b, a + b + 4.0, "C"});
        set.holes.push_back(hole("BH" + std::to_string(k), x, y, t.ground(x, y), ivs));
    }
    return set;
}

/// Every `every`-th hole stops 1 m into B, like trial pits beside deep boreholes: the base of B
/// is then known at fewer holes than the base of A.
inline field::BoreholeSet withShallowHoles(field::BoreholeSet set, std::size_t every = 3) {
    for (std::size_t k = 0; k < set.holes.size(); k += every) {
        auto& ivs = set.holes[k].intervals;
        ivs.pop_back(); // C
        ivs.back().baseDepthM = ivs.back().topDepthM + 1.0;
    }
    return set;
}

} // namespace strata::model::test
