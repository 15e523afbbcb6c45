#include "strata/core/VoxelVolume.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace strata {

std::size_t voxelTypeSize(VoxelType type) {
    switch (type) {
    case VoxelType::Int8:
    case VoxelType::UInt8: return 1;
    case VoxelType::Int16:
    case VoxelType::UInt16: return 2;
    case VoxelType::Int32: return 4;
    }
    return 1;
}

std::string_view voxelTypeName(VoxelType type) {
    switch (type) {
    case VoxelType::Int8: return "int8";
    case VoxelType::UInt8: return "uint8";
    case VoxelType::Int16: return "int16";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Int32: return "int32";
    }
    return "?";
}

VoxelType parseVoxelType(std::string_view name) {
    for (auto t : {VoxelType::Int8, VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16,
                   VoxelType::Int32})
        if (voxelTypeName(t) == name) return t;
    throw ValueError("voxel type '" + std::string(name) +
                     "' is not one of int8, uint8, int16, uint16, int32");
}

std::pair<std::int64_t, std::int64_t> voxelTypeRange(VoxelType type) {
    switch (type) {
    case VoxelType::Int8: return {-128, 127};
    case VoxelType::UInt8: return {0, 255};
    case VoxelType::Int16: return {-32768, 32767};
    case VoxelType::UInt16: return {0, 65535};
    case VoxelType::Int32: return {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
    }
    return {0, 0};
}

void VoxelGeometry::validate() const {
    grid.validate();
    if (!std::isfinite(zBase)) throw ValueError("voxel grid: z origin is not finite");
    if (!(dz > 0.0) || !std::isfinite(dz))
        throw ValueError("voxel grid: voxel height dz = " + shortestDecimal(dz) + " m is not > 0");
    if (nz == 0) throw ValueError("voxel grid: nz = 0 layers");
}

VoxelVolume VoxelVolume::allocate(const VoxelGeometry& geometry, VoxelType type, VoxelOrder order) {
    geometry.validate();
    auto count = geometry.voxelCount();
    if (count / geometry.nz != geometry.grid.cellCount() ||
        count > std::numeric_limits<std::size_t>::max() / voxelTypeSize(type))
        throw ValueError("voxel grid: size overflows");
    VoxelVolume v;
    v.geometry = geometry;
    v.type = type;
    v.order = order;
    v.data.assign(count * voxelTypeSize(type), 0);
    return v;
}

std::uint64_t VoxelVolume::index(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    const auto& g = geometry.grid;
    if (order == VoxelOrder::XFastest) return i + std::uint64_t(g.nx) * (j + std::uint64_t(g.ny) * k);
    return k + std::uint64_t(geometry.nz) * (i + std::uint64_t(g.nx) * j);
}

std::int64_t VoxelVolume::label(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    const std::uint8_t* p = data.data() + index(i, j, k) * voxelTypeSize(type);
    switch (type) {
    case VoxelType::Int8: return std::int8_t(*p);
    case VoxelType::UInt8: return *p;
    case VoxelType::Int16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case VoxelType::UInt16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case VoxelType::Int32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    }
    return 0;
}

void VoxelVolume::setLabel(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::int64_t value) {
    std::uint8_t* p = data.data() + index(i, j, k) * voxelTypeSize(type);
    switch (type) {
    case VoxelType::Int8: *p = std::uint8_t(std::int8_t(value)); break;
    case VoxelType::UInt8: *p = std::uint8_t(value); break;
    case VoxelType::Int16: { auto v = std::int16_t(value); std::memcpy(p, &v, 2); break; }
    case VoxelType::UInt16: { auto v = std::uint16_t(value); std::memcpy(p, &v, 2); break; }
    case VoxelType::Int32: { auto v = std::int32_t(value); std::memcpy(p, &v, 4); break; }
    }
}

} // namespace strata
