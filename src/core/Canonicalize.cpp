#include "strata/core/StackBuilder.hpp"
#include "strata/core/StackGrid.hpp"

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
        // The sink merges, drops and checks the tops (naming cell and interval) as they come.
        thread_local std::vector<float> values;
        values.resize(props.size());
        for (auto k = in.offsets()[c], e = in.offsets()[c + 1]; k < e; ++k) {
            for (std::size_t p = 0; p < props.size(); ++p) values[p] = props[p].values[k];
            sink.push(mats[k], tops[k], values);
        }
        if (!flags.empty()) sink.setFlags(flags[c]);
    });
    out.setVoxelSource(in.voxelSource());
    return out;
}

} // namespace strata
