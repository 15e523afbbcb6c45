// Display colours of materials: the table's own, else a fixed qualitative palette.

#include "strata/io/image/MaterialPng.hpp"

#include <array>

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
} // namespace

Rgb materialDisplayColour(const MaterialTable& materials, MaterialId id) {
    if (id == kUnknownMaterial)
        return {255, 255, 255};
    if (materials.contains(id))
        if (const auto& c = materials.at(id).colour)
            return *c;
    return kPaired[(id - 1u) % kPaired.size()];
}

} // namespace strata::io
