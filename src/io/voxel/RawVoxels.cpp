// Raw label volumes with a JSON sidecar (see RawVoxels.hpp for the keys).

#include "strata/io/voxel/RawVoxels.hpp"

#include "io/common/InputLimits.hpp"
#include "io/voxel/RawSidecar.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <bit>
#include <fstream>
#include <system_error>

namespace strata::io {

namespace {

/// Reverse the bytes of every label (labels of `size` bytes).
void swapBytes(std::uint8_t* data, std::size_t bytes, std::size_t size) {
    if (size == 1)
        return;
    for (std::size_t p = 0; p + size <= bytes; p += size)
        std::reverse(data + p, data + p + size);
}

void readRawBytes(const std::filesystem::path& raw, const detail::RawSidecar& s, VoxelVolume& v) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(raw, ec))
        throw IoError(raw.string() + ": no such raw file (named by " + s.path.string() + ")");
    const auto size = std::filesystem::file_size(raw, ec);
    if (ec)
        throw IoError(raw.string() + ": cannot read the file size: " + ec.message());
    const std::string what = s.path.string() + ": nx * ny * nz";
    const auto labels =
        checkedProduct({s.geometry.grid.nx, s.geometry.grid.ny, s.geometry.nz}, what.c_str());
    const auto bytes = checkedProduct({labels, voxelTypeSize(s.type)}, what.c_str());
    // Checked before allocating: a sidecar must not make us reserve what the file lacks.
    if (size != bytes)
        throw ParseError(raw.string() + ": holds " + std::to_string(size) + " bytes but " +
                         s.path.string() + " declares " + std::to_string(s.geometry.grid.nx) +
                         " x " + std::to_string(s.geometry.grid.ny) + " x " +
                         std::to_string(s.geometry.nz) + " labels of " +
                         std::string(voxelTypeName(s.type)) + " (" + std::to_string(bytes) +
                         " bytes)");
    v = VoxelVolume::allocate(s.geometry, s.type, s.order);
    std::ifstream in(raw, std::ios::binary);
    if (!in)
        throw IoError(raw.string() + ": cannot open the raw file");
    in.read(reinterpret_cast<char*>(v.data.data()), std::streamsize(v.data.size()));
    if (std::uint64_t(in.gcount()) != bytes)
        throw IoError(raw.string() + ": read only " + std::to_string(in.gcount()) + " of " +
                      std::to_string(bytes) + " bytes");
    if (s.bigEndian != (std::endian::native == std::endian::big))
        swapBytes(v.data.data(), v.data.size(), voxelTypeSize(s.type));
}

void writeRawBytes(const VoxelVolume& v, const std::filesystem::path& tmp,
                   const std::filesystem::path& target) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
        throw IoError(target.string() + ": cannot open the temporary file for writing");
    const std::size_t size = voxelTypeSize(v.type);
    if (std::endian::native == std::endian::little || size == 1) {
        out.write(reinterpret_cast<const char*>(v.data.data()), std::streamsize(v.data.size()));
    } else {
        // Sidecars written here are always little-endian: swap through a small buffer.
        std::vector<std::uint8_t> buf;
        for (std::size_t p = 0; p < v.data.size(); p += buf.size()) {
            std::size_t n = std::min<std::size_t>(v.data.size() - p, std::size_t(1) << 20);
            buf.assign(v.data.begin() + std::ptrdiff_t(p), v.data.begin() + std::ptrdiff_t(p + n));
            swapBytes(buf.data(), n, size);
            out.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(n));
        }
    }
    out.close();
    if (!out)
        throw IoError(target.string() + ": write error");
}

} // namespace

VoxelVolume readRawVoxels(const std::filesystem::path& path) {
    const bool isSidecar = path.extension() == ".json";
    auto sidecarPath = path;
    if (!isSidecar)
        sidecarPath.replace_extension(".json");
    auto s = detail::readRawSidecar(sidecarPath);
    // The raw file the user named wins over the sidecar's `data` key.
    const auto raw = isSidecar ? s.data : path;
    VoxelVolume v;
    readRawBytes(raw, s, v);
    v.nodata = s.nodata;
    v.legend = std::move(s.legend);
    return v;
}

void writeRawVoxels(const VoxelVolume& volume, const std::filesystem::path& sidecarPath) {
    auto json = sidecarPath.parent_path() / (sidecarPath.stem().string() + ".json");
    auto raw = sidecarPath.parent_path() / (sidecarPath.stem().string() + ".raw");
    try {
        volume.geometry.validate();
    } catch (const ValueError& e) {
        throw ValueError(json.string() + ": " + e.what());
    }
    if (volume.data.size() != volume.geometry.voxelCount() * voxelTypeSize(volume.type))
        throw ValueError(json.string() + ": the volume holds " +
                         std::to_string(volume.data.size()) + " bytes, not " +
                         std::to_string(volume.geometry.voxelCount()) + " labels of " +
                         std::string(voxelTypeName(volume.type)));
    AtomicFile rawOut(raw), jsonOut(json);
    writeRawBytes(volume, rawOut.tempPath(), raw);
    {
        std::ofstream out(jsonOut.tempPath(), std::ios::binary | std::ios::trunc);
        out << detail::rawSidecarText(volume, raw.filename().string());
        out.close();
        if (!out)
            throw IoError(json.string() + ": write error");
    }
    // The raw file first: a sidecar never describes a raw file that is not there yet.
    rawOut.commit();
    jsonOut.commit();
}

} // namespace strata::io
