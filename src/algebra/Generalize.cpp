#include "strata/algebra/Generalize.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace strata::algebra {

namespace {

/// One input interval ending: at height `top` (metres above z_base) stack `block` moves on.
struct TopEvent {
    float top;
    std::uint32_t block;
};

/// Per-thread state of the sweep, kept between cells so per-material arrays are allocated
/// once per thread; only the entries a cell touched are reset.
struct SweepScratch {
    std::vector<std::uint32_t> count;      // block cells currently in each material
    std::vector<std::uint32_t> valueCount; // of those, cells inside their stack (with values)
    std::vector<double> propSum;           // sum of their property values, material-major
    std::vector<std::uint8_t> listed;      // material is in `present`
    std::vector<MaterialId> present;       // materials with a (possibly stale) count
    std::vector<TopEvent> events;
    std::vector<std::uint64_t> cells;    // input cell of each block member
    std::vector<std::uint32_t> position; // current interval of each block member

    void prepare(std::size_t materials, std::size_t props) {
        if (count.size() != materials || propSum.size() != materials * props) {
            count.assign(materials, 0);
            valueCount.assign(materials, 0);
            propSum.assign(materials * props, 0.0);
            listed.assign(materials, 0);
            present.clear();
        }
        for (auto m : present) {
            count[m] = valueCount[m] = 0;
            listed[m] = 0;
            std::fill_n(propSum.begin() + std::ptrdiff_t(m * props), props, 0.0);
        }
        present.clear();
    }
};

/// What the sweep of one block adds to the totals.
struct BlockStats {
    double misclassifiedCellM = 0.0; // sum over block cells of misclassified height, metres
};

class BlockSweep {
  public:
    BlockSweep(const StackGrid& in, SweepScratch& s) : m_in(in), m_s(s) {
        m_props = in.properties().size();
        m_s.prepare(in.materials().size(), m_props);
    }

    BlockStats run(StackSink& sink) {
        collectEvents();
        for (std::uint32_t b = 0; b < m_s.cells.size(); ++b)
            enter(b);
        BlockStats stats;
        const auto k = std::uint32_t(m_s.cells.size());
        double prev = 0.0;
        std::size_t e = 0;
        while (e < m_s.events.size()) {
            const float t = m_s.events[e].top;
            const double h = double(t) - prev;
            if (h > 0.0) {
                const MaterialId m = majority();
                if (m != m_runMaterial)
                    flush(sink, float(prev));
                m_runMaterial = m;
                m_runWeight += h * m_s.valueCount[m];
                for (std::size_t q = 0; q < m_props; ++q)
                    m_runSum[q] += h * m_s.propSum[m * m_props + q];
                stats.misclassifiedCellM += h * double(k - m_s.count[m]);
                prev = t;
            }
            for (; e < m_s.events.size() && m_s.events[e].top == t; ++e) {
                const auto b = m_s.events[e].block;
                leave(b);
                ++m_s.position[b];
                enter(b);
            }
        }
        flush(sink, float(prev));
        return stats;
    }

    void addCell(std::uint64_t cell) { m_s.cells.push_back(cell); }
    void clearCells() { m_s.cells.clear(); }

  private:
    void collectEvents() {
        m_s.events.clear();
        m_s.position.assign(m_s.cells.size(), 0);
        for (std::uint32_t b = 0; b < m_s.cells.size(); ++b)
            for (float t : m_in.stack(m_s.cells[b]).top)
                m_s.events.push_back({t, b});
        // Ties by block member keep the order, and so every floating-point sum, fixed.
        std::sort(m_s.events.begin(), m_s.events.end(), [](const TopEvent& a, const TopEvent& b) {
            return a.top < b.top || (a.top == b.top && a.block < b.block);
        });
        m_runMaterial = kNoRun;
        m_runWeight = 0.0;
        m_runSum.assign(m_props, 0.0);
        m_value.resize(m_props);
    }

    /// Material of block member b at its current position, and whether it has values.
    MaterialId materialOf(std::uint32_t b, bool& inside) const {
        const auto s = m_in.stack(m_s.cells[b]);
        inside = m_s.position[b] < s.size();
        return inside ? s.material[m_s.position[b]] : kUnknownMaterial;
    }

    void enter(std::uint32_t b) { update(b, +1); }
    void leave(std::uint32_t b) { update(b, -1); }

    void update(std::uint32_t b, int sign) {
        bool inside = false;
        const MaterialId m = materialOf(b, inside);
        if (!m_s.listed[m]) {
            m_s.listed[m] = 1;
            m_s.present.push_back(m);
        }
        m_s.count[m] = std::uint32_t(std::int64_t(m_s.count[m]) + sign);
        if (!inside)
            return;
        m_s.valueCount[m] = std::uint32_t(std::int64_t(m_s.valueCount[m]) + sign);
        const auto k = m_in.offsets()[m_s.cells[b]] + m_s.position[b];
        double* sum = m_s.propSum.data() + m * m_props;
        for (std::size_t q = 0; q < m_props; ++q)
            sum[q] = m_s.valueCount[m] ? sum[q] + sign * double(m_in.properties()[q].values[k])
                                       : 0.0; // exactly 0 when empty: no drift carried on
    }

    /// The material covering most block cells now; ties to the smallest known id.
    MaterialId majority() {
        MaterialId best = kUnknownMaterial;
        std::uint32_t bestCount = 0;
        std::size_t kept = 0;
        for (auto m : m_s.present) {
            const auto c = m_s.count[m];
            if (c == 0) {
                m_s.listed[m] = 0;
                continue;
            }
            m_s.present[kept++] = m;
            const bool better =
                c > bestCount ||
                (c == bestCount && (best == kUnknownMaterial || m < best) && m != kUnknownMaterial);
            if (better) {
                best = m;
                bestCount = c;
            }
        }
        m_s.present.resize(kept);
        return best;
    }

    void flush(StackSink& sink, float top) {
        if (m_runMaterial == kNoRun)
            return;
        for (std::size_t q = 0; q < m_props; ++q)
            m_value[q] = m_runWeight > 0.0 ? float(m_runSum[q] / m_runWeight) : 0.0f;
        sink.push(MaterialId(m_runMaterial), top, m_value);
        m_runWeight = 0.0;
        std::fill(m_runSum.begin(), m_runSum.end(), 0.0);
    }

    static constexpr std::uint32_t kNoRun = UINT32_MAX;
    const StackGrid& m_in;
    SweepScratch& m_s;
    std::size_t m_props = 0;
    std::uint32_t m_runMaterial = kNoRun;
    double m_runWeight = 0.0;
    std::vector<double> m_runSum;
    std::vector<float> m_value;
};

/// Known volume of a grid: sum of known intervals' thickness times the cell area.
double knownVolume(const StackGrid& g, unsigned threads) {
    const auto cells = std::int64_t(g.cellCount());
    std::vector<double> perCell(std::size_t(cells), 0.0);
    const int nthreads = threads ? int(threads) : std::max(1, omp_get_max_threads());
#pragma omp parallel for schedule(static) num_threads(nthreads) if (cells > 4096)
    for (std::int64_t c = 0; c < cells; ++c) {
        const auto s = g.stack(std::uint64_t(c));
        double sum = 0.0, below = 0.0;
        for (std::size_t k = 0; k < s.size(); ++k) {
            if (s.material[k] != kUnknownMaterial)
                sum += double(s.top[k]) - below;
            below = s.top[k];
        }
        perCell[std::size_t(c)] = sum;
    }
    double total = 0.0; // summed in cell order: the same bytes for any thread count
    for (double v : perCell)
        total += v;
    return total * g.grid().dx * g.grid().dy;
}

std::uint32_t blocks(std::uint32_t n, std::uint32_t factor) {
    return std::uint32_t((std::uint64_t(n) + factor - 1) / factor);
}

} // namespace

LodResult generalize(const StackGrid& input, const LodSpec& spec) {
    if (spec.factorX == 0 || spec.factorY == 0)
        throw ValueError("level of detail: factor " + std::to_string(spec.factorX) + " x " +
                         std::to_string(spec.factorY) +
                         " has a zero; each factor is the number of input cells per output "
                         "cell along that axis and must be at least 1");
    LodResult result;
    result.knownVolumeM3 = knownVolume(input, spec.threads);
    if (spec.factorX == 1 && spec.factorY == 1) {
        result.grid = input;
        return result;
    }
    const Grid2D& g = input.grid();
    StackBuildSpec out;
    out.grid = g;
    out.grid.dx = g.dx * spec.factorX;
    out.grid.dy = g.dy * spec.factorY;
    out.grid.nx = blocks(g.nx, spec.factorX);
    out.grid.ny = blocks(g.ny, spec.factorY);
    out.zBase = input.zBase();
    out.materials = input.materials();
    for (const auto& p : input.properties())
        out.properties.push_back({p.name, p.unit});
    const auto flags = input.cellFlags();
    out.cellFlags = !flags.empty();
    out.threads = spec.threads;

    std::vector<double> misclassified(out.grid.cellCount(), 0.0);
    auto producer = [&](std::uint64_t cell, StackSink& sink) {
        thread_local SweepScratch scratch;
        BlockSweep sweep(input, scratch);
        sweep.clearCells();
        const auto ij = out.grid.cellIndex(cell);
        const auto i0 = ij.i * spec.factorX, j0 = ij.j * spec.factorY;
        const auto i1 = std::min<std::uint64_t>(g.nx, std::uint64_t(i0) + spec.factorX);
        const auto j1 = std::min<std::uint64_t>(g.ny, std::uint64_t(j0) + spec.factorY);
        std::uint8_t common = 0xff;
        for (std::uint64_t j = j0; j < j1; ++j)
            for (std::uint64_t i = i0; i < i1; ++i) {
                const auto c = i + std::uint64_t(g.nx) * j;
                sweep.addCell(c);
                if (!flags.empty())
                    common &= flags[c];
            }
        misclassified[cell] = sweep.run(sink).misclassifiedCellM;
        if (!flags.empty())
            sink.setFlags(common);
    };
    result.grid = buildStackGrid(out, producer);
    result.grid.setVoxelSource(input.voxelSource()); // every output top is an input top
    double sum = 0.0;
    for (double v : misclassified)
        sum += v;
    result.misclassifiedVolumeM3 = sum * g.dx * g.dy;
    return result;
}

} // namespace strata::algebra
