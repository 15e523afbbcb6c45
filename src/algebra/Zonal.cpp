#include "strata/algebra/Zonal.hpp"

#include "strata/algebra/Congruence.hpp"

#include "AlgebraDetail.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace strata::algebra {

namespace {

// Fixed, so the order of the floating-point sums does not depend on the thread count.
constexpr std::uint64_t kCellsPerBlock = 1024;
constexpr std::uint32_t kNoZone = std::numeric_limits<std::uint32_t>::max();

/// Heights summed over cells for one zone, metres (times the cell area gives m3).
struct ZoneSums {
    double total = 0.0;    // zone thickness
    double known = 0.0;    // of it, where the model is known
    double material = 0.0; // of it, where the model has the material
};

struct BlockEntry {
    std::uint32_t zone;
    ZoneSums sums;
};

/// Sums of the zones one thread touched in the current block, in a dense array; only the
/// touched entries are written out and reset, so a block costs what it touches.
class ZoneAccumulator {
  public:
    explicit ZoneAccumulator(std::size_t zones) : m_sums(zones), m_seen(zones, 0) {}
    void add(std::uint32_t zone, double total, double known, double material) {
        if (!m_seen[zone]) {
            m_seen[zone] = 1;
            m_touched.push_back(zone);
        }
        auto& s = m_sums[zone];
        s.total += total;
        s.known += known;
        s.material += material;
    }
    void flush(std::vector<BlockEntry>& out) {
        std::sort(m_touched.begin(), m_touched.end());
        for (auto z : m_touched) {
            out.push_back({z, m_sums[z]});
            m_sums[z] = {};
            m_seen[z] = 0;
        }
        m_touched.clear();
    }

  private:
    std::vector<ZoneSums> m_sums;
    std::vector<std::uint8_t> m_seen;
    std::vector<std::uint32_t> m_touched;
};

/// Runs cellFn(cell, accumulator) over all cells in parallel and returns the sums per zone,
/// reduced block after block in cell order.
template <class CellFn>
std::vector<ZoneSums> sumZones(std::uint64_t cells, std::size_t zoneCount, unsigned threads,
                               const CellFn& cellFn) {
    const auto nblocks = std::int64_t((cells + kCellsPerBlock - 1) / kCellsPerBlock);
    std::vector<std::vector<BlockEntry>> blocks(static_cast<std::size_t>(nblocks));
#pragma omp parallel num_threads(threads) if (nblocks > 1)
    {
        ZoneAccumulator acc(zoneCount);
#pragma omp for schedule(dynamic, 1)
        for (std::int64_t b = 0; b < nblocks; ++b) {
            const std::uint64_t first = std::uint64_t(b) * kCellsPerBlock;
            const std::uint64_t last = std::min(cells, first + kCellsPerBlock);
            for (std::uint64_t c = first; c < last; ++c)
                cellFn(c, acc);
            acc.flush(blocks[std::size_t(b)]);
        }
    }
    std::vector<ZoneSums> sums(zoneCount);
    for (const auto& block : blocks)
        for (const auto& e : block) {
            sums[e.zone].total += e.sums.total;
            sums[e.zone].known += e.sums.known;
            sums[e.zone].material += e.sums.material;
        }
    return sums;
}


void requireMeasurable(const StackGrid& model, MaterialId material) {
    if (material == kUnknownMaterial)
        throw ValueError("zonal percentage: the unknown material has no percentage, since "
                         "percentages are of the known volume of a zone; name a material");
    if (!model.materials().contains(material))
        throw ValueError("zonal percentage: material id " + std::to_string(material) +
                         " is not in the model's table of " +
                         std::to_string(model.materials().size()) + " materials");
    detail::requireMetricHorizontal(model.grid(), "zonal percentage");
}

/// Sweeps one cell's zone stack against its model stack, both in world heights: one pass over
/// the model's intervals, each read once or, where a zone boundary cuts it, twice.
void sweepCell(StackView m, double mBase, StackView z, double zBase, MaterialId target,
               ZoneAccumulator& acc) {
    const std::size_t nm = m.size();
    std::size_t k = 0;    // first model interval whose top is above the zone's bottom
    double kLo = mBase;   // bottom of model interval k
    double zlo = zBase;
    for (std::size_t q = 0; q < z.size(); ++q) {
        const double zhi = zBase + double(z.top[q]);
        if (z.material[q] != kUnknownMaterial) {
            while (k < nm && mBase + double(m.top[k]) <= zlo)
                kLo = mBase + double(m.top[k++]);
            double known = 0.0, mat = 0.0, lo = kLo;
            for (std::size_t t = k; t < nm && lo < zhi; ++t) {
                const double hi = mBase + double(m.top[t]);
                if (m.material[t] != kUnknownMaterial) {
                    const double overlap = std::min(hi, zhi) - std::max(lo, zlo);
                    known += overlap;
                    if (m.material[t] == target)
                        mat += overlap;
                }
                lo = hi;
            }
            acc.add(z.material[q], zhi - zlo, known, mat);
        }
        zlo = zhi;
    }
}

double percentOf(const ZoneSums& s) {
    return s.known > 0.0 ? 100.0 * s.material / s.known : std::numeric_limits<double>::quiet_NaN();
}

field::ZoneRow rowOf(const ZoneSums& s, double cellAreaM2) {
    field::ZoneRow row;
    row.percent = percentOf(s);
    row.volumeM3 = s.material * cellAreaM2;
    row.zoneVolumeM3 = s.total * cellAreaM2;
    return row;
}

constexpr float kNoValue = std::numeric_limits<float>::quiet_NaN();

} // namespace

ZonalResult zonalPercentage(const StackGrid& model, MaterialId material, const StackGrid& zones,
                            const ZonalOptions& options) {
    requireMeasurable(model, material);
    requireCongruent(model.grid(), zones.grid(), "model", "zones");
    const unsigned threads = detail::threadCount(options.threads);
    const std::size_t zoneCount = zones.materials().size();
    auto sums =
        sumZones(model.cellCount(), zoneCount, threads, [&](std::uint64_t c, ZoneAccumulator& acc) {
            sweepCell(model.stack(c), model.zBase(), zones.stack(c), zones.zBase(), material, acc);
        });
    ZonalResult result;
    result.table.material = model.materials().at(material).name;
    const double area = model.grid().dx * model.grid().dy;
    std::vector<float> percent(zoneCount, kNoValue);
    for (std::size_t z = 1; z < zoneCount; ++z) {
        percent[z] = float(percentOf(sums[z]));
        if (!(sums[z].total > 0.0))
            continue;
        auto row = rowOf(sums[z], area);
        row.zone = zones.materials().at(MaterialId(z)).name;
        row.code = zones.materials().at(MaterialId(z)).code;
        result.table.rows.push_back(std::move(row));
    }
    const auto ids = zones.materialIds();
    result.field = detail::withColumn(
        zones, {"percent", "%"},
        [&](std::uint64_t, std::uint64_t first, std::span<float> out) {
            for (std::size_t k = 0; k < out.size(); ++k) out[k] = percent[ids[first + k]];
        },
        threads);
    return result;
}

ZonalResult zonalPercentage(const StackGrid& model, MaterialId material,
                            const field::ScalarRaster& zones, const ZonalOptions& options) {
    requireMeasurable(model, material);
    requireCongruent(model.grid(), zones.grid, "model", "zones");
    if (zones.values.size() != model.cellCount())
        throw ValueError("zonal percentage: the zone raster has " +
                         std::to_string(zones.values.size()) + " values for " +
                         std::to_string(model.cellCount()) + " cells; give one per cell");
    std::vector<double> numbers;
    for (std::size_t c = 0; c < zones.values.size(); ++c) {
        const double v = zones.values[c];
        if (std::isnan(v))
            continue;
        if (!std::isfinite(v)) {
            auto ij = model.grid().cellIndex(c);
            throw ValueError("zonal percentage: the zone raster holds " + shortestDecimal(v) +
                             " at cell (" + std::to_string(ij.i) + ", " + std::to_string(ij.j) +
                             "); zone numbers must be finite (NaN = no zone)");
        }
        numbers.push_back(v == 0.0 ? 0.0 : v); // -0 and +0 are one zone
    }
    std::sort(numbers.begin(), numbers.end());
    numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
    std::vector<std::uint32_t> zoneOf(zones.values.size(), kNoZone);
    for (std::size_t c = 0; c < zones.values.size(); ++c)
        if (!std::isnan(zones.values[c]))
            zoneOf[c] =
                std::uint32_t(std::lower_bound(numbers.begin(), numbers.end(), zones.values[c]) -
                              numbers.begin());

    const unsigned threads = detail::threadCount(options.threads);
    auto sums = sumZones(model.cellCount(), numbers.size(), threads,
                         [&](std::uint64_t c, ZoneAccumulator& acc) {
                             if (zoneOf[c] == kNoZone)
                                 return;
                             auto s = model.stack(c);
                             double known = 0.0, mat = 0.0, bottom = 0.0;
                             for (std::size_t k = 0; k < s.size(); ++k) {
                                 const double h = double(s.top[k]) - bottom;
                                 bottom = double(s.top[k]);
                                 if (s.material[k] == kUnknownMaterial)
                                     continue;
                                 known += h;
                                 if (s.material[k] == material)
                                     mat += h;
                             }
                             acc.add(zoneOf[c], bottom, known, mat);
                         });
    ZonalResult result;
    result.table.material = model.materials().at(material).name;
    const double area = model.grid().dx * model.grid().dy;
    std::vector<float> percent(numbers.size(), kNoValue);
    for (std::size_t z = 0; z < numbers.size(); ++z) {
        percent[z] = float(percentOf(sums[z]));
        if (!(sums[z].total > 0.0))
            continue;
        auto row = rowOf(sums[z], area);
        row.zone = shortestDecimal(numbers[z]);
        result.table.rows.push_back(std::move(row));
    }
    result.field = detail::withColumn(
        model, {"percent", "%"},
        [&](std::uint64_t c, std::uint64_t, std::span<float> out) {
            std::fill(out.begin(), out.end(), zoneOf[c] == kNoZone ? kNoValue : percent[zoneOf[c]]);
        },
        threads);
    return result;
}

} // namespace strata::algebra
