#include "strata/render/Image.hpp"

#include "strata/util/Error.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace strata::render {

ImageDifference compareImages(const RenderedImage& a, const RenderedImage& b) {
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
        throw ValueError("compare images: sizes differ (" + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                         std::to_string(b.height) + ")");
    const std::size_t n = std::size_t(a.width) * a.height;
    double sum = 0.0;
    std::size_t off = 0;
    for (std::size_t p = 0; p < n; ++p) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c]);
            sum += double(d) * d;
            worst = std::max(worst, std::abs(d));
        }
        off += worst > 2;
    }
    ImageDifference r;
    r.rmse = n ? std::sqrt(sum / double(3 * n)) : 0.0;
    r.psnrDb = r.rmse > 0.0 ? 20.0 * std::log10(255.0 / r.rmse)
                            : std::numeric_limits<double>::infinity();
    r.shareOff2 = n ? double(off) / double(n) : 0.0;
    return r;
}

} // namespace strata::render
