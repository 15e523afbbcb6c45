// Stacks -> voxels: each voxel takes f_m at its centre.

#include "strata/core/VoxelConversion.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

namespace strata {

namespace {
// The code as an integer label, if it is one.
std::optional<std::int64_t> integerCode(const std::string& code) {
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(code.data(), code.data() + code.size(), v);
    if (ec != std::errc() || ptr != code.data() + code.size() || code.empty()) return std::nullopt;
    return v;
}
} // namespace

std::vector<std::int64_t> materialLabels(const MaterialTable& materials, VoxelType type,
                                         std::int64_t nodata) {
    auto [lo, hi] = voxelTypeRange(type);
    std::vector<std::int64_t> labels(materials.size(), nodata);
    std::int64_t largest = std::max<std::int64_t>(0, lo - 1);
    for (std::size_t id = 1; id < materials.size(); ++id) {
        const auto& m = materials.entries()[id];
        const auto v = integerCode(m.code);
        if (!v) continue;
        if (*v < lo || *v > hi)
            throw ValueError("material '" + m.name + "' has code " + m.code + ", outside the " +
                             std::string(voxelTypeName(type)) + " range [" + std::to_string(lo) +
                             ", " + std::to_string(hi) + "]");
        if (*v == nodata)
            throw ValueError("material '" + m.name + "' has code " + m.code +
                             ", the same as the nodata label");
        labels[id] = *v;
        largest = std::max(largest, *v);
    }
    // Materials whose code is no integer (new classes of map algebra, AGS codes) take the
    // next free labels above the largest integer code.
    for (std::size_t id = 1; id < materials.size(); ++id) {
        const auto& m = materials.entries()[id];
        if (integerCode(m.code)) continue;
        std::int64_t next = largest + 1;
        if (next == nodata) ++next;
        if (next > hi)
            throw ValueError("material " + std::to_string(id) + " ('" + m.name + "') has code '" +
                             m.code + "', which is not an integer voxel label, and no label of " +
                             std::string(voxelTypeName(type)) + " is left for it");
        labels[id] = largest = next;
    }
    return labels;
}

VoxelSpec defaultVoxelSpec(const StackGrid& grid, std::optional<double> dzM) {
    VoxelSpec spec;
    if (const auto& src = grid.voxelSource(); src && !dzM) {
        spec.dz = src->dz;
        spec.nz = src->nz;
        spec.type = src->type;
        if (src->nodata) {
            spec.nodata = *src->nodata;
            return spec;
        }
    } else {
        if (!dzM)
            throw ValueError("the model does not come from voxels, so its voxel height is "
                             "unknown; give one (--dz)");
        spec.dz = *dzM;
        std::int64_t lo = 0, hi = 0;
        for (std::size_t id = 1; id < grid.materials().size(); ++id) {
            std::int64_t v = 0;
            const auto& code = grid.materials().entries()[id].code;
            if (std::from_chars(code.data(), code.data() + code.size(), v).ec == std::errc()) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        spec.type = VoxelType::Int32;
        for (auto t : {VoxelType::UInt8, VoxelType::Int8, VoxelType::UInt16, VoxelType::Int16}) {
            auto [tlo, thi] = voxelTypeRange(t);
            // Keep one value free for nodata.
            if (lo >= tlo && hi <= thi && (lo > tlo || hi < thi)) {
                spec.type = t;
                break;
            }
        }
    }
    auto [tlo, thi] = voxelTypeRange(spec.type);
    spec.nodata = tlo < 0 ? tlo : thi;
    return spec;
}

namespace {
void storeLabel(std::uint8_t* p, VoxelType type, std::int64_t value) {
    switch (type) {
    case VoxelType::Int8: *p = std::uint8_t(std::int8_t(value)); break;
    case VoxelType::UInt8: *p = std::uint8_t(value); break;
    case VoxelType::Int16: { auto v = std::int16_t(value); std::memcpy(p, &v, 2); break; }
    case VoxelType::UInt16: { auto v = std::uint16_t(value); std::memcpy(p, &v, 2); break; }
    case VoxelType::Int32: { auto v = std::int32_t(value); std::memcpy(p, &v, 4); break; }
    }
}
} // namespace

VoxelVolume toVoxels(const StackGrid& grid, const VoxelSpec& spec) {
    if (!(spec.dz > 0.0) || !std::isfinite(spec.dz))
        throw ValueError("voxel height dz = " + shortestDecimal(spec.dz) + " m is not > 0");
    std::uint32_t nz = spec.nz;
    if (nz == 0) {
        double layers = std::ceil(double(grid.maxTop()) / spec.dz - 1e-9);
        if (layers > double(UINT32_MAX))
            throw ValueError("the model is " + shortestDecimal(grid.maxTop()) +
                             " m high: too many voxel layers of " + shortestDecimal(spec.dz) +
                             " m");
        nz = std::max<std::uint32_t>(1, std::uint32_t(layers));
    }
    auto labels = materialLabels(grid.materials(), spec.type, spec.nodata);
    VoxelGeometry geom{grid.grid(), grid.zBase(), spec.dz, nz};
    auto v = VoxelVolume::allocate(geom, spec.type, spec.order);
    v.nodata = spec.nodata;
    for (std::size_t id = 1; id < grid.materials().size(); ++id) {
        auto m = grid.materials().entries()[id];
        // A material given a label keeps it as its code, so the file reads back the same.
        if (!integerCode(m.code)) m.code = std::to_string(labels[id]);
        v.legend[labels[id]] = std::move(m);
    }
    const auto cells = std::int64_t(grid.cellCount());
    const std::size_t width = voxelTypeSize(spec.type);
    const std::uint64_t stride = spec.order == VoxelOrder::ZFastest ? 1 : grid.cellCount();
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::int64_t c = 0; c < cells; ++c) {
        auto s = grid.stack(std::uint64_t(c));
        std::uint64_t first = spec.order == VoxelOrder::ZFastest ? std::uint64_t(c) * nz
                                                                 : std::uint64_t(c);
        std::size_t k = 0;
        for (std::uint32_t z = 0; z < nz; ++z) {
            double h = (double(z) + 0.5) * spec.dz;
            while (k < s.size() && double(s.top[k]) < h) ++k;
            std::int64_t label = k < s.size() ? labels[s.material[k]] : spec.nodata;
            storeLabel(v.data.data() + (first + z * stride) * width, spec.type, label);
        }
    }
    return v;
}

} // namespace strata
