#include "strata/core/StackBuilder.hpp"
#include "strata/core/StackGrid.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <span>
#include <string>
#include <vector>

namespace strata {

StackGrid canonicalize(const StackGrid& in) {
    const auto& props = in.properties();
    const auto flags = in.cellFlags();
    StackBuildSpec spec;
    spec.grid = in.grid();
    spec.zBase = in.zBase();
    spec.materials = in.materials();
    for (const auto& p : props) spec.properties.push_back({p.name, p.unit});
    spec.cellFlags = !flags.empty();
    // Keep the input's offset width: a grid made wide stays wide (0 intervals fit any width).
    spec.narrowOffsetLimit = in.offsets().width() == OffsetWidth::Wide64 ? 0 : UINT32_MAX;
    const auto mats = in.materialIds();
    const auto tops = in.tops();
    StackGrid out = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        // The sink merges and drops; the check is here so that the error names the input's
        // interval (the sink knows only its position in the built stack).
        thread_local std::vector<float> buffer;
        buffer.resize(props.size());
        const std::span<float> values = buffer; // a local: thread_local reads cost every push
        float prev = 0.0f;
        for (auto b = in.offsets()[c], k = b, e = in.offsets()[c + 1]; k < e; ++k) {
            if (tops[k] < prev) {
                auto ij = in.grid().cellIndex(c);
                throw ValueError("cell (" + std::to_string(ij.i) + ", " + std::to_string(ij.j) +
                                 "), interval " + std::to_string(k - b) + ": top " +
                                 shortestDecimal(tops[k]) + " m is below the interval under it (" +
                                 shortestDecimal(prev) + " m); tops must not decrease");
            }
            prev = tops[k] > prev ? tops[k] : prev; // NaN leaves prev: the sink refuses it
            for (std::size_t p = 0; p < props.size(); ++p) values[p] = props[p].values[k];
            sink.push(mats[k], tops[k], values);
        }
        if (!flags.empty()) sink.setFlags(flags[c]);
    });
    out.setVoxelSource(in.voxelSource());
    return out;
}

} // namespace strata
