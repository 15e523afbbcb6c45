#pragma once
/// @file Variogram.hpp
/// @brief Experimental semivariograms of scattered data and weighted least-squares fits of the
/// spherical and exponential models, for ordinary kriging.

#include "strata/model/KdTree.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace strata::model {

/// Variogram model family.
enum class VariogramModel {
    Auto,        ///< fit both and keep the one with the lower weighted misfit
    Spherical,   ///< gamma = c0 + c (1.5 h/a - 0.5 (h/a)^3) for h < a, c0 + c beyond
    Exponential, ///< gamma = c0 + c (1 - exp(-3 h / a)), a = practical range (95 % of the sill)
};

/// Short name of a model: "auto", "spherical", "exponential".
std::string_view variogramModelName(VariogramModel model);

/// A fitted semivariogram gamma(h), value units squared (m^2 for thickness or elevation).
struct Variogram {
    VariogramModel model = VariogramModel::Exponential; ///< Spherical or Exponential
    double nugget = 0.0;                                ///< c0 >= 0, value units squared
    double partialSill = 0.0; ///< c >= 0, value units squared (sill = nugget + partialSill)
    double rangeM = 1.0;      ///< range a > 0, metres (practical range for Exponential)
    double misfit = 0.0;      ///< weighted sum of squared residuals of the fit (0 if defaulted)
    bool isDefault = false;   ///< true if too few lags to fit: a default model was used

    /// gamma(h) for h >= 0 metres; gamma(0) = 0 (the nugget is a jump just above 0).
    double operator()(double hM) const;
    /// Covariance C(h) = sill - gamma(h), value units squared; C(0) = sill.
    double covariance(double hM) const;
    /// nugget + partialSill.
    double sill() const { return nugget + partialSill; }
};

/// One lag bin of an experimental variogram.
struct VariogramLag {
    double meanDistM = 0.0;  ///< mean pair distance in the bin, metres
    double gamma = 0.0;      ///< half the mean squared difference, value units squared
    std::uint64_t pairs = 0; ///< number of pairs in the bin
};

/// Options of the experimental variogram and of the fit.
struct VariogramOptions {
    VariogramModel model = VariogramModel::Auto; ///< family to fit
    std::uint32_t lags = 15; ///< number of equal-width lag bins up to the cutoff
    /// Points beyond this are subsampled (seeded, deterministic) so the pair count stays
    /// below maxPoints^2 / 2: O(maxPoints^2) time whatever the input size.
    std::uint32_t maxPoints = 2000;
};

/// Experimental semivariogram: equal-width bins from 0 to a cutoff of half the diagonal of the
/// points' bounding box (the usual rule: pairs farther apart are few and unreliable).
/// Empty bins are dropped. Cost O(min(n, maxPoints)^2).
std::vector<VariogramLag> experimentalVariogram(std::span<const Point2> points,
                                                std::span<const double> values,
                                                const VariogramOptions& options);

/// Fit a model to an experimental variogram by weighted least squares with weights
/// N_j / h_j^2 (Cressie's pair-count weighting as in gstat's fit.method 7), nugget >= 0 and
/// partial sill >= 0: for each trial range the fit is linear in (nugget, partial sill) and
/// solved exactly under the sign constraints; the range is searched on a log grid from 1/20
/// of the first lag to 4 times the largest distance, then refined by golden section.
/// With fewer than 3 lags (1-3 points, or all pairs at one distance) it returns a default:
/// Exponential, nugget 0, sill = data variance (1 if 0), range = half the largest distance
/// (isDefault = true). Cost O(lags x 200).
Variogram fitVariogram(std::span<const VariogramLag> lags, VariogramModel model,
                       double dataVariance, double maxDistM);

/// experimentalVariogram + fitVariogram in one call.
Variogram fitVariogram(std::span<const Point2> points, std::span<const double> values,
                       const VariogramOptions& options);

} // namespace strata::model
