#include "support/SyntheticModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace strata::test {

namespace {
std::uint64_t splitmix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
double uniform(std::uint64_t& s) { return double(splitmix(s) >> 11) * 0x1.0p-53; }

struct Wave {
    double kx, ky, phase, amp;
};
struct Lens {
    double cx, cy, rx, ry, zc, halfThick;
    std::int64_t label;
};

/// The random ingredients of a model, derived from the spec alone.
struct LayeredField {
    std::vector<std::int64_t> palette;
    std::uint32_t L = 1;
    std::vector<std::vector<Wave>> waves;
    std::vector<Lens> lenses;
};

LayeredField makeField(const LayeredSpec& spec) {
    LayeredField fld;
    auto& palette = fld.palette;
    palette = spec.palette;
    if (palette.empty())
        for (int k = 1; k <= 9; ++k) palette.push_back(k);
    std::uint64_t seed = spec.seed * 7919 + 17;
    const std::uint32_t L = fld.L = std::max<std::uint32_t>(1, spec.layers);
    auto& waves = fld.waves;
    waves.resize(L);
    for (auto& w : waves)
        for (int m = 0; m < 3; ++m)
            w.push_back({2 * std::numbers::pi * (0.5 + 2 * uniform(seed)) / spec.nx,
                         2 * std::numbers::pi * (0.5 + 2 * uniform(seed)) / spec.ny,
                         2 * std::numbers::pi * uniform(seed), 0.04 + 0.05 * uniform(seed)});
    for (std::uint32_t l = 0; l < spec.lenses; ++l)
        fld.lenses.push_back({uniform(seed) * spec.nx, uniform(seed) * spec.ny,
                              (0.05 + 0.2 * uniform(seed)) * spec.nx,
                              (0.05 + 0.2 * uniform(seed)) * spec.ny, (0.1 + 0.6 * uniform(seed)),
                              0.01 + 0.02 * uniform(seed), palette[(l * 5 + 3) % palette.size()]});
    return fld;
}

/// Top of formation l at column (x, y) in cell units, as a fraction of nz, given the one below.
double formationTop(const LayeredField& fld, std::uint32_t l, double x, double y, double prev) {
    double f = 0.9 * double(l + 1) / double(fld.L);
    for (const auto& w : fld.waves[l]) f += w.amp * std::sin(w.kx * x + w.ky * y + w.phase);
    if (l + 1 == fld.L) return std::clamp(f, std::max(prev, 0.6), 0.97);
    return std::clamp(f, prev, 1.0);
}

void store(std::uint8_t* p, VoxelType t, std::int64_t v) {
    switch (t) {
    case VoxelType::Int8: *p = std::uint8_t(std::int8_t(v)); break;
    case VoxelType::UInt8: *p = std::uint8_t(v); break;
    case VoxelType::Int16: { auto x = std::int16_t(v); std::memcpy(p, &x, 2); break; }
    case VoxelType::UInt16: { auto x = std::uint16_t(v); std::memcpy(p, &x, 2); break; }
    case VoxelType::Int32: { auto x = std::int32_t(v); std::memcpy(p, &x, 4); break; }
    }
}
} // namespace

VoxelVolume makeLayeredVolume(const LayeredSpec& spec) {
    VoxelGeometry g;
    g.grid = {spec.x0, spec.y0, spec.dx, spec.dy, spec.nx, spec.ny, spec.srs};
    g.zBase = spec.zBase;
    g.dz = spec.dz;
    g.nz = spec.nz;
    auto v = VoxelVolume::allocate(g, spec.type, spec.order);
    v.nodata = spec.nodata;
    const auto fld = makeField(spec);
    const auto& palette = fld.palette;
    const auto& lenses = fld.lenses;
    const std::uint32_t L = fld.L;
    const std::int64_t air = spec.nodata ? *spec.nodata : palette[L % palette.size()];
    const std::uint32_t nz = spec.nz;
    const std::size_t width = voxelTypeSize(spec.type);
    const auto cells = std::int64_t(g.grid.cellCount());
    // Per cell: runs (end voxel, label) bottom-up, then written in the volume's order.
    const std::size_t maxRuns = L + 2 * lenses.size() + 2;
    std::vector<std::uint32_t> runEnd(std::size_t(cells) * maxRuns);
    std::vector<std::int64_t> runLabel(std::size_t(cells) * maxRuns);
    std::vector<std::uint32_t> runCount(static_cast<std::size_t>(cells));
#pragma omp parallel for schedule(static)
    for (std::int64_t c = 0; c < cells; ++c) {
        double x = double(c % spec.nx), y = double(c / spec.nx);
        std::uint32_t* ends = &runEnd[std::size_t(c) * maxRuns];
        std::int64_t* labels = &runLabel[std::size_t(c) * maxRuns];
        std::uint32_t n = 0;
        double prev = 0.0;
        for (std::uint32_t l = 0; l < L; ++l) {
            double b = formationTop(fld, l, x, y, prev);
            prev = b;
            auto end = std::uint32_t(std::lround(b * nz));
            std::int64_t label = palette[l % palette.size()];
            for (const auto& s : lenses) {
                double r = ((x - s.cx) / s.rx) * ((x - s.cx) / s.rx) +
                           ((y - s.cy) / s.ry) * ((y - s.cy) / s.ry);
                if (r >= 1.0) continue;
                auto lo = std::uint32_t(std::lround((s.zc - s.halfThick * (1 - r)) * nz));
                auto hi = std::uint32_t(std::lround((s.zc + s.halfThick * (1 - r)) * nz));
                std::uint32_t start = n ? ends[n - 1] : 0;
                if (lo <= start || hi >= end || lo >= hi) continue;
                ends[n] = lo, labels[n++] = label;
                ends[n] = hi, labels[n++] = s.label;
            }
            if (n && labels[n - 1] == label) --n;
            ends[n] = end, labels[n++] = label;
        }
        ends[n] = nz, labels[n++] = air;
        runCount[std::size_t(c)] = n;
    }
    if (spec.order == VoxelOrder::ZFastest) {
#pragma omp parallel for schedule(static)
        for (std::int64_t c = 0; c < cells; ++c) {
            const std::uint32_t* ends = &runEnd[std::size_t(c) * maxRuns];
            const std::int64_t* labels = &runLabel[std::size_t(c) * maxRuns];
            std::uint32_t k = 0;
            for (std::uint32_t r = 0; r < runCount[std::size_t(c)]; ++r)
                for (; k < std::min(ends[r], nz); ++k)
                    store(v.data.data() + (std::size_t(c) * nz + k) * width, spec.type, labels[r]);
        }
    }
    if (spec.order == VoxelOrder::XFastest) {
        // Slab by slab with a run cursor per cell, so writes are sequential.
        std::vector<std::uint32_t> cursor(std::size_t(cells), 0);
        for (std::uint32_t k = 0; k < nz; ++k) {
            std::uint8_t* slab = v.data.data() + std::size_t(k) * std::size_t(cells) * width;
#pragma omp parallel for schedule(static)
            for (std::int64_t c = 0; c < cells; ++c) {
                auto& r = cursor[std::size_t(c)];
                const std::uint32_t* ends = &runEnd[std::size_t(c) * maxRuns];
                while (ends[r] <= k) ++r;
                store(slab + std::size_t(c) * width, spec.type,
                      runLabel[std::size_t(c) * maxRuns + r]);
            }
        }
    }
    return v;
}

std::vector<std::uint32_t> formationTops(const LayeredSpec& spec, std::uint32_t i,
                                         std::uint32_t j) {
    const auto fld = makeField(spec);
    std::vector<std::uint32_t> tops;
    double prev = 0.0;
    for (std::uint32_t l = 0; l < fld.L; ++l) {
        prev = formationTop(fld, l, double(i), double(j), prev);
        tops.push_back(std::uint32_t(std::lround(prev * spec.nz)));
    }
    return tops;
}

LayeredSpec thesisDataset(char name) {
    LayeredSpec s;
    s.type = VoxelType::UInt8;
    switch (name) {
    case 'A': s.nx = 200, s.ny = 250, s.nz = 320, s.layers = 9, s.lenses = 6; break;
    case 'B': s.nx = 400, s.ny = 500, s.nz = 400, s.layers = 12, s.lenses = 10; break;
    case 'C': s.nx = 800, s.ny = 1000, s.nz = 800, s.layers = 13, s.lenses = 14; break;
    default: throw std::invalid_argument("thesis datasets are A, B and C");
    }
    s.seed = std::uint64_t(name);
    return s;
}

Legend geotopLithoklasseLegend() {
    // GeoTOP lithoklasse codes and the colours of TNO's legend.
    return {
        {0, {"antropogeen", "0", Rgb{200, 200, 200}}},
        {1, {"organisch materiaal (veen)", "1", Rgb{157, 78, 64}}},
        {2, {"klei", "2", Rgb{0, 146, 0}}},
        {3, {"kleiig zand, zandige klei en leem", "3", Rgb{194, 207, 92}}},
        {5, {"zand fijn", "5", Rgb{255, 255, 0}}},
        {6, {"zand midden", "6", Rgb{243, 225, 6}}},
        {7, {"zand grof", "7", Rgb{231, 195, 22}}},
        {8, {"grind", "8", Rgb{216, 163, 32}}},
        {9, {"schelpen", "9", Rgb{95, 95, 255}}},
    };
}

} // namespace strata::test
