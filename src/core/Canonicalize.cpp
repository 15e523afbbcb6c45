#include "strata/core/StackGrid.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <string>

namespace strata {

StackGrid canonicalize(const StackGrid& in) {
    const auto& props = in.properties();
    const auto mats = in.materialIds();
    const auto tops = in.tops();
    std::vector<MaterialId> material;
    std::vector<float> top;
    std::vector<std::vector<float>> values(props.size());
    material.reserve(mats.size());
    top.reserve(tops.size());
    std::vector<std::uint64_t> counts(in.cellCount());

    auto sameAsLast = [&](std::uint64_t k) {
        if (material.back() != mats[k]) return false;
        for (std::size_t p = 0; p < props.size(); ++p)
            if (values[p].back() != props[p].values[k]) return false;
        return true;
    };
    for (std::uint64_t c = 0; c < in.cellCount(); ++c) {
        auto b = in.offsets()[c], e = in.offsets()[c + 1];
        std::size_t start = material.size();
        float prev = 0.0f;
        for (auto k = b; k < e; ++k) {
            if (tops[k] < prev) {
                auto ij = in.grid().cellIndex(c);
                throw ValueError("cell (" + std::to_string(ij.i) + ", " + std::to_string(ij.j) +
                                 "), interval " + std::to_string(k - b) + ": top " +
                                 shortestDecimal(tops[k]) + " m is below the interval under it (" +
                                 shortestDecimal(prev) + " m); tops must not decrease");
            }
            if (tops[k] == prev) continue; // zero thickness: the interval holds no volume
            prev = tops[k];
            if (material.size() > start && sameAsLast(k)) {
                top.back() = tops[k];
                continue;
            }
            material.push_back(mats[k]);
            top.push_back(tops[k]);
            for (std::size_t p = 0; p < props.size(); ++p) values[p].push_back(props[p].values[k]);
        }
        // Above the last top is unknown anyway, so a trailing unknown interval says nothing.
        while (material.size() > start && material.back() == kUnknownMaterial) {
            material.pop_back();
            top.pop_back();
            for (auto& v : values) v.pop_back();
        }
        counts[c] = material.size() - start;
    }
    OffsetArray offsets(counts.size() + 1, in.offsets().width());
    std::uint64_t sum = 0;
    for (std::size_t c = 0; c < counts.size(); ++c) {
        offsets.set(c, sum);
        sum += counts[c];
    }
    offsets.set(counts.size(), sum);
    StackGrid out(in.grid(), in.zBase(), in.materials(), std::move(offsets), std::move(material),
                  std::move(top));
    for (std::size_t p = 0; p < props.size(); ++p)
        out.addProperty({props[p].name, props[p].unit, std::move(values[p])});
    out.setCellFlags({in.cellFlags().begin(), in.cellFlags().end()});
    out.setVoxelSource(in.voxelSource());
    return out;
}

} // namespace strata
