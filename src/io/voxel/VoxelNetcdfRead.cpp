// Reading the labels of a voxel NetCDF file: into a dense volume (hyperslabs along the
// slowest dimension scattered into the target order) or slab by slab into stacks.

#include "io/voxel/VoxelNetcdfLayout.hpp"

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace strata::io {

namespace {

using detail::Axis;
using detail::VoxelFileLayout;

/// Bytes read per nc_get_vara call: big enough to amortise the call, small beside a volume.
constexpr std::size_t kBatchBytes = std::size_t(8) << 20;

/// Where file index (a0, a1, a2) lands in the target: origin + sum of a_p * stride[p], in
/// labels; a descending axis has a negative stride.
struct Scatter {
    std::array<std::int64_t, 3> stride{};
    std::int64_t origin = 0;
};

/// The scatter of a layout into a target whose x, y, z strides are `roleStride`.
Scatter scatterFor(const VoxelFileLayout& layout, const std::array<std::int64_t, 3>& roleStride) {
    Scatter s;
    for (std::size_t p = 0; p < 3; ++p) {
        const auto& d = layout.dims[p];
        std::int64_t st = roleStride[std::size_t(d.role)];
        if (d.descending) {
            s.origin += std::int64_t(d.length - 1) * st;
            st = -st;
        }
        s.stride[p] = st;
    }
    return s;
}

/// Copy `count` slices of the slowest dimension, starting at file index `first`, from a
/// file-ordered buffer to their places in `dst`.
template <std::size_t N>
void scatterSlices(const std::uint8_t* src, std::size_t first, std::size_t count, const Scatter& s,
                   std::size_t n1, std::size_t n2, std::uint8_t* dst) {
    for (std::size_t a0 = first; a0 < first + count; ++a0)
        for (std::size_t a1 = 0; a1 < n1; ++a1) {
            const std::uint8_t* row = src + ((a0 - first) * n1 + a1) * n2 * N;
            std::int64_t at =
                s.origin + std::int64_t(a0) * s.stride[0] + std::int64_t(a1) * s.stride[1];
            for (std::size_t a2 = 0; a2 < n2; ++a2, at += s.stride[2])
                std::memcpy(dst + std::size_t(at) * N, row + a2 * N, N);
        }
}

void scatter(std::size_t size, const std::uint8_t* src, std::size_t first, std::size_t count,
             const Scatter& s, std::size_t n1, std::size_t n2, std::uint8_t* dst) {
    switch (size) {
    case 1:
        scatterSlices<1>(src, first, count, s, n1, n2, dst);
        break;
    case 2:
        scatterSlices<2>(src, first, count, s, n1, n2, dst);
        break;
    default:
        scatterSlices<4>(src, first, count, s, n1, n2, dst);
        break;
    }
}

/// Slices per read: about kBatchBytes, rounded up to whole chunks along the slowest
/// dimension, because a read that cuts a compressed chunk makes the next read inflate it
/// again (a z-band of chunks rarely fits HDF5's chunk cache).
std::size_t batchSlices(const NetcdfFile& file, const VoxelFileLayout& layout) {
    const std::size_t sliceBytes = layout.sliceLabels() * voxelTypeSize(layout.variable.type);
    std::size_t batch = std::max<std::size_t>(kBatchBytes / std::max<std::size_t>(sliceBytes, 1), 1);
    int storage = NC_CONTIGUOUS;
    std::size_t chunks[NC_MAX_VAR_DIMS] = {};
    if (file.format() == NC_FORMAT_NETCDF4 &&
        nc_inq_var_chunking(file.id(), layout.variable.id, &storage, chunks) == NC_NOERR &&
        storage == NC_CHUNKED && chunks[0] > 0)
        batch = (batch + chunks[0] - 1) / chunks[0] * chunks[0];
    return std::min(batch, layout.dims[0].length);
}

/// Read `count` slices of the slowest dimension from `first` into `out`.
void readSlices(const NetcdfFile& file, const VoxelFileLayout& layout, std::size_t first,
                std::size_t count, std::uint8_t* out) {
    const std::size_t start[3] = {first, 0, 0};
    const std::size_t shape[3] = {count, layout.dims[1].length, layout.dims[2].length};
    try {
        file.checkRead(nc_get_vara(file.id(), layout.variable.id, start, shape, out),
                       layout.variable.id);
    } catch (const IoError& e) {
        // Where in the volume: a damaged chunk is found by its slice.
        throw IoError(std::string(e.what()) + " (at " + layout.dims[0].coordName + " index " +
                      std::to_string(first) + ")");
    }
}

/// Read every label into a volume whose x, y, z strides are `roleStride`.
void readLabels(const NetcdfFile& file, const VoxelFileLayout& layout,
                const std::array<std::int64_t, 3>& roleStride, VoxelVolume& volume,
                const ProgressFn& progress) {
    const auto& d = layout.dims;
    const std::size_t n0 = d[0].length, n1 = d[1].length, n2 = d[2].length;
    const std::size_t size = voxelTypeSize(layout.variable.type);
    const Scatter s = scatterFor(layout, roleStride);
    // Same order and no flips: the file bytes are the volume bytes.
    const bool direct = s.origin == 0 && s.stride[2] == 1 && s.stride[1] == std::int64_t(n2) &&
                        s.stride[0] == std::int64_t(n1 * n2);
    const std::size_t batch = batchSlices(file, layout);
    std::vector<std::uint8_t> buffer(direct ? 0 : batch * n1 * n2 * size);
    for (std::size_t a0 = 0; a0 < n0; a0 += batch) {
        const std::size_t count = std::min(batch, n0 - a0);
        if (direct) {
            readSlices(file, layout, a0, count, volume.data.data() + a0 * n1 * n2 * size);
        } else {
            readSlices(file, layout, a0, count, buffer.data());
            scatter(size, buffer.data(), a0, count, s, n1, n2, volume.data.data());
        }
        reportProgress(progress, "reading", double(a0 + count) / double(n0));
    }
}

VoxelVolume readVolume(const NetcdfFile& file, const VoxelFileLayout& layout,
                       const ProgressFn& progress) {
    const auto& g = layout.geometry;
    const bool zFastest = layout.dims[2].role == Axis::Z;
    auto volume = VoxelVolume::allocate(g, layout.variable.type,
                                        zFastest ? VoxelOrder::ZFastest : VoxelOrder::XFastest);
    volume.nodata = layout.nodata;
    volume.legend = layout.legend;
    const std::int64_t nx = g.grid.nx, ny = g.grid.ny, nz = g.nz;
    const std::array<std::int64_t, 3> roleStride =
        zFastest ? std::array<std::int64_t, 3>{nz, nz * nx, 1}
                 : std::array<std::int64_t, 3>{1, nx, nx * ny};
    readLabels(file, layout, roleStride, volume, progress);
    return volume;
}

/// z is the slowest dimension: feed the encoder one x-fastest slab at a time, bottom first.
StackGrid encodeSlabs(const NetcdfFile& file, const VoxelFileLayout& layout,
                      const ProgressFn& progress, const StackBuildOptions& build) {
    const auto& d = layout.dims;
    const auto& g = layout.geometry;
    const std::size_t nz = d[0].length, n1 = d[1].length, n2 = d[2].length;
    const std::size_t size = voxelTypeSize(layout.variable.type);
    const std::size_t slabBytes = n1 * n2 * size;
    SlabStackEncoder encoder(g, layout.variable.type, layout.nodata, build);
    // Within a slab the target is x-fastest; the z stride is irrelevant.
    const Scatter s = scatterFor(layout, {1, std::int64_t(g.grid.nx), 0});
    const bool reorder = d[1].role != Axis::Y || d[1].descending || d[2].descending;
    const bool zDown = d[0].descending;
    const std::size_t batch = batchSlices(file, layout);
    std::vector<std::uint8_t> buffer(batch * slabBytes), slab(reorder ? slabBytes : 0);
    for (std::size_t done = 0; done < nz;) {
        const std::size_t count = std::min(batch, nz - done);
        const std::size_t fileStart = zDown ? nz - done - count : done;
        readSlices(file, layout, fileStart, count, buffer.data());
        for (std::size_t q = 0; q < count; ++q) {
            const std::size_t k = done + q;
            const std::size_t local = (zDown ? nz - 1 - k : k) - fileStart;
            const std::uint8_t* src = buffer.data() + local * slabBytes;
            if (reorder) {
                scatter(size, src, 0, 1, s, n1, n2, slab.data());
                src = slab.data();
            }
            encoder.addSlab({src, slabBytes});
        }
        done += count;
        reportProgress(progress, "reading", double(done) / double(nz));
    }
    return encoder.finish(layout.legend);
}

} // namespace

VoxelVolume readVoxelNetcdf(const std::filesystem::path& path,
                            const VoxelNetcdfReadOptions& options) {
    detail::ClassicHeader header;
    auto file = detail::openVoxelFile(path, header);
    auto layout = detail::inspectVoxelFile(file, header, options);
    return readVolume(file, layout, options.progress);
}

StackGrid readVoxelNetcdfAsStacks(const std::filesystem::path& path,
                                  const VoxelNetcdfReadOptions& options,
                                  const StackBuildOptions& build) {
    detail::ClassicHeader header;
    auto file = detail::openVoxelFile(path, header);
    auto layout = detail::inspectVoxelFile(file, header, options);
    if (layout.dims[0].role == Axis::Z)
        return encodeSlabs(file, layout, options.progress, build);
    VoxelVolume volume = readVolume(file, layout, options.progress);
    file.close();
    return buildStacks(volume, build);
}

} // namespace strata::io
