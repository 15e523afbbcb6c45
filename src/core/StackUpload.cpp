#include "strata/core/StackUpload.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <string>

namespace strata {

std::uint64_t StackUpload::ownedBytes() const {
    std::uint64_t bytes = cellTop.size() * sizeof(float);
    for (const auto& t : tiles)
        bytes += t.offsets.size() * sizeof(std::uint32_t) +
                 t.materialWords.size() * sizeof(std::uint32_t);
    return bytes;
}

std::size_t StackUpload::tileOfRow(std::uint32_t j) const {
    auto it = std::upper_bound(tiles.begin(), tiles.end(), j,
                               [](std::uint32_t row, const UploadTile& t) { return row < t.firstRow; });
    return std::size_t(it - tiles.begin()) - 1;
}

namespace {
UploadTile makeTile(const StackGrid& grid, std::uint32_t firstRow, std::uint32_t rowCount) {
    const auto& offsets = grid.offsets();
    const std::uint64_t nx = grid.grid().nx;
    const std::uint64_t c0 = firstRow * nx, c1 = (firstRow + rowCount) * nx;
    UploadTile t;
    t.firstRow = firstRow;
    t.rowCount = rowCount;
    t.firstInterval = offsets[c0];
    const std::uint64_t n = offsets[c1] - t.firstInterval;
    t.offsets.resize(c1 - c0 + 1);
    for (std::uint64_t c = c0; c <= c1; ++c)
        t.offsets[c - c0] = std::uint32_t(offsets[c] - t.firstInterval);
    t.materialWords.assign((n + 1) / 2, 0u);
    auto ids = grid.materialIds().subspan(t.firstInterval, n);
    for (std::uint64_t k = 0; k < n; ++k)
        t.materialWords[k >> 1] |= std::uint32_t(ids[k]) << ((k & 1u) * 16u);
    t.tops = grid.tops().subspan(t.firstInterval, n);
    return t;
}
} // namespace

StackUpload makeStackUpload(const StackGrid& grid, std::uint64_t maxIntervalsPerTile) {
    if (maxIntervalsPerTile == 0 || maxIntervalsPerTile > UINT32_MAX)
        throw ValueError("stack upload: intervals per tile must be in 1 .. 2^32 - 1, got " +
                         std::to_string(maxIntervalsPerTile));
    StackUpload up;
    const auto& g = grid.grid();
    const auto& offsets = grid.offsets();
    up.cellTop.resize(grid.cellCount());
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        const auto b = offsets[c], e = offsets[c + 1];
        up.cellTop[c] = e > b ? grid.tops()[e - 1] : 0.0f;
        up.maxTop = std::max(up.maxTop, up.cellTop[c]);
        up.maxStackSize = std::max<std::uint64_t>(up.maxStackSize, e - b);
    }
    std::uint32_t first = 0;
    while (first < g.ny) {
        const std::uint64_t start = offsets[std::uint64_t(first) * g.nx];
        std::uint32_t rows = 0;
        while (first + rows < g.ny &&
               offsets[std::uint64_t(first + rows + 1) * g.nx] - start <= maxIntervalsPerTile)
            ++rows;
        if (rows == 0)
            throw ValueError("stack upload: row " + std::to_string(first) + " alone holds " +
                             std::to_string(offsets[std::uint64_t(first + 1) * g.nx] - start) +
                             " intervals, more than a buffer may address (" +
                             std::to_string(maxIntervalsPerTile) + ")");
        up.tiles.push_back(makeTile(grid, first, rows));
        first += rows;
    }
    return up;
}

} // namespace strata
