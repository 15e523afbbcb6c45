// Display colours of materials: the table's own, else a fixed qualitative palette that gives
// every material of a model its own colour.

#include "strata/io/image/MaterialPng.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace strata::io {

namespace {
/// ColorBrewer "Paired" (12 classes), in ColorBrewer's order: distinguishable pairs, fine for
/// colour-blind readers in most pairs, and printable.
constexpr std::array<Rgb, 12> kPaired{{{0xa6, 0xce, 0xe3},
                                       {0x1f, 0x78, 0xb4},
                                       {0xb2, 0xdf, 0x8a},
                                       {0x33, 0xa0, 0x2c},
                                       {0xfb, 0x9a, 0x99},
                                       {0xe3, 0x1a, 0x1c},
                                       {0xfd, 0xbf, 0x6f},
                                       {0xff, 0x7f, 0x00},
                                       {0xca, 0xb2, 0xd6},
                                       {0x6a, 0x3d, 0x9a},
                                       {0xff, 0xff, 0x99},
                                       {0xb1, 0x59, 0x28}}};

struct Lab {
    double l, a, b;
};

/// CIELAB (D65) of an sRGB colour: distances in it (Delta E 1976) follow perceived difference
/// far better than distances in RGB.
Lab toLab(Rgb c) {
    auto linear = [](std::uint8_t v) {
        const double u = v / 255.0;
        return u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4);
    };
    const double r = linear(c.r), g = linear(c.g), b = linear(c.b);
    const double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
    const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
    auto f = [](double t) {
        return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
    };
    const double fx = f(x), fy = f(y), fz = f(z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double distance2(const Lab& p, const Lab& q) {
    return (p.l - q.l) * (p.l - q.l) + (p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b);
}

/// Paired, then colours picked one by one from a 15-step sRGB lattice (lightness 30..90, so
/// none is near the black ink or the white of unknown) as the candidate farthest in CIELAB from
/// all picked so far and from white: each new colour is as distinct as the lattice allows
/// (Delta E >= 23 among the first 40, >= 12 among all), and the first index wins a tie, so the
/// palette is the same on every run and platform that rounds pow and cbrt alike.
std::vector<Rgb> makePalette() {
    std::vector<Rgb> out(kPaired.begin(), kPaired.end());
    std::vector<Rgb> cand;
    std::vector<Lab> candLab;
    for (int r = 0; r <= 255; r += 15)
        for (int g = 0; g <= 255; g += 15)
            for (int b = 0; b <= 255; b += 15) {
                const Rgb c{std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
                const Lab lab = toLab(c);
                if (lab.l >= 30.0 && lab.l <= 90.0) {
                    cand.push_back(c);
                    candLab.push_back(lab);
                }
            }
    std::vector<double> nearest(cand.size(), std::numeric_limits<double>::infinity());
    auto take = [&](const Lab& picked) {
        for (std::size_t k = 0; k < cand.size(); ++k)
            nearest[k] = std::min(nearest[k], distance2(candLab[k], picked));
    };
    take(toLab({255, 255, 255}));
    for (const Rgb& c : kPaired)
        take(toLab(c));
    while (out.size() < kPaletteSize) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < cand.size(); ++k)
            if (nearest[k] > nearest[best])
                best = k;
        out.push_back(cand[best]);
        take(candLab[best]);
    }
    return out;
}
} // namespace

Rgb paletteColour(std::size_t index) {
    static const std::vector<Rgb> palette = makePalette();
    return palette[index % palette.size()];
}

Rgb materialDisplayColour(const MaterialTable& materials, MaterialId id) {
    if (id == kUnknownMaterial)
        return {255, 255, 255};
    if (materials.contains(id))
        if (const auto& c = materials.at(id).colour)
            return *c;
    return paletteColour(id - 1u);
}

} // namespace strata::io
