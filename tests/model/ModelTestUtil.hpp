#pragma once
// Checks shared by the model tests: the invariants every layer-cake model must satisfy.

#include "model/SyntheticBoreholes.hpp"
#include "strata/model/LayerCake.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace strata::model::test {

/// The fixed interpolators on the k-d tree, simplest first (linear has tests of its own).
inline constexpr InterpolatorKind kAll[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                            InterpolatorKind::Kriging,
                                            InterpolatorKind::UniversalKriging};

/// Default layer-cake options with one interpolator and a cell size in metres.
inline LayerCakeOptions optionsFor(InterpolatorKind kind, double cellM) {
    LayerCakeOptions o;
    o.cellSizeM = cellM;
    o.interpolator.kind = kind;
    return o;
}

/// Every stack valid and canonical, and outside borehole cells the materials strictly follow
/// the column downwards (ids 1.. top to bottom): no horizon crosses another.
inline void expectHorizonsNeverCross(const LayerCakeResult& r) {
    ASSERT_NO_THROW(r.grid.validate());
    EXPECT_TRUE(r.grid.isCanonical());
    auto flags = r.grid.cellFlags();
    ASSERT_EQ(flags.size(), r.grid.cellCount());
    for (std::uint64_t c = 0; c < r.grid.cellCount(); ++c) {
        if (flags[c] & kCellFlagBorehole)
            continue;
        auto s = r.grid.stack(c);
        for (std::size_t k = 0; k < s.size(); ++k) {
            ASSERT_NE(s.material[k], kUnknownMaterial) << "cell " << c;
            ASSERT_LE(s.material[k], r.column.units.size()) << "cell " << c;
            if (k > 0) {
                ASSERT_LT(s.material[k], s.material[k - 1]) << "cell " << c << " interval " << k;
            }
        }
    }
}

/// The material a log says lies at depth d (metres below the collar), unknown in gaps.
inline MaterialId loggedMaterial(const field::Borehole& h, double d, const MaterialTable& m) {
    for (const auto& iv : h.intervals)
        if (d > iv.topDepthM && d <= iv.baseDepthM) {
            if (iv.unit.empty())
                return kUnknownMaterial;
            return m.findByCode(iv.unit).value_or(MaterialId(65535));
        }
    return kUnknownMaterial;
}

/// In each kept borehole's cell the stack reproduces its log within 1 mm of every boundary.
inline void expectExactAtBoreholes(const LayerCakeResult& r, const field::BoreholeSet& set) {
    constexpr double kTolM = 1e-3;
    std::size_t checked = 0;
    for (const auto& h : set.holes) {
        if (std::find(r.boreholesUsed.begin(), r.boreholesUsed.end(), h.id) ==
            r.boreholesUsed.end()) {
            continue;
        }
        auto cell = r.grid.grid().cellAt(h.x, h.y);
        if (!cell)
            continue;
        EXPECT_TRUE(r.grid.cellFlags()[r.grid.grid().cellNumber(*cell)] & kCellFlagBorehole)
            << h.id;
        auto c = r.grid.grid().centreX(cell->i), cy = r.grid.grid().centreY(cell->j);
        for (const auto& iv : h.intervals) {
            if (iv.baseDepthM - iv.topDepthM < 4 * kTolM)
                continue;
            for (double d : {iv.topDepthM + kTolM, 0.5 * (iv.topDepthM + iv.baseDepthM),
                             iv.baseDepthM - kTolM}) {
                auto want = loggedMaterial(h, d, r.grid.materials());
                auto got = r.grid.sample({c, cy, h.collarZ - d});
                ASSERT_EQ(got, want) << h.id << " at depth " << d << " m";
            }
        }
        ++checked;
    }
    EXPECT_GT(checked, 0u);
}

/// The fit of each horizon's own variable by the horizon's name in crossValidate records:
/// "top", and "base:CODE" for "thickness:CODE" or "depth:CODE".
inline std::map<std::string, const VariableFit*> fitsByHorizon(const LayerCakeResult& r) {
    std::map<std::string, const VariableFit*> out;
    for (const auto& f : r.fits) {
        auto colon = f.variable.find(':');
        out[colon == std::string::npos ? f.variable : "base:" + f.variable.substr(colon + 1)] = &f;
    }
    return out;
}

} // namespace strata::model::test
