// Isosurface normals (thesis 4.5.2, 7.2.1): surface points are face centres of interval
// cuboids; the normal is the sum of kernel unit vectors towards isomaterial samples.

#include "strata/algebra/Normals.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/util/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace strata::algebra {

namespace {

/// A face centre: x, y in SRS units, h in metres above z_base (heights stay relative to the
/// base so that a face on a top samples exactly that top, whatever z_base is).
struct FacePoint {
    double x, y, h;
};

/// The unit vectors of the kernel cells, z fastest, and the cell offsets.
struct Kernel {
    int n = 0;
    double kx = 0, ky = 0, kz = 0;
    std::vector<std::array<double, 3>> unit; // n^3, index c + n (b + n a); centre = zero
};

Kernel makeKernel(int n, double kx, double ky, double kz) {
    Kernel k{n, kx, ky, kz, {}};
    const int half = n / 2;
    k.unit.resize(std::size_t(n) * n * n);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            for (int c = 0; c < n; ++c) {
                std::array<double, 3> d{(a - half) * kx, (b - half) * ky, (c - half) * kz};
                const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                if (len > 0)
                    d = {d[0] / len, d[1] / len, d[2] / len};
                k.unit[std::size_t(c + n * (b + n * a))] = d;
            }
    return k;
}

/// Sum of the unit vectors towards isomaterial kernel cells around p.
std::array<double, 3> kernelSum(const StackGrid& grid, const Kernel& k, const FacePoint& p,
                                MaterialId iso) {
    const int half = k.n / 2;
    std::array<double, 3> sum{0, 0, 0};
    for (int a = 0; a < k.n; ++a) {
        const double x = p.x + (a - half) * k.kx;
        for (int b = 0; b < k.n; ++b) {
            const double y = p.y + (b - half) * k.ky;
            const auto cell = grid.grid().cellAt(x, y);
            const std::array<double, 3>* u = &k.unit[std::size_t(k.n * (b + k.n * a))];
            if (!cell) {
                if (iso == kUnknownMaterial)
                    for (int c = 0; c < k.n; ++c)
                        for (int q = 0; q < 3; ++q)
                            sum[q] += u[c][q];
                continue;
            }
            const StackView s = grid.stack(*cell);
            // Kernel heights increase with c: one binary search, then a forward walk.
            std::size_t kk = 0;
            bool located = false;
            for (int c = 0; c < k.n; ++c) {
                const double h = p.h + (c - half) * k.kz;
                MaterialId m = kUnknownMaterial;
                if (h > 0.0) {
                    if (!located) {
                        kk = s.intervalAt(h);
                        located = true;
                    } else {
                        while (kk < s.size() && h > double(s.top[kk]))
                            ++kk;
                    }
                    if (kk < s.size())
                        m = s.material[kk];
                }
                if (m == iso)
                    for (int q = 0; q < 3; ++q)
                        sum[q] += u[c][q];
            }
        }
    }
    return sum;
}

/// Face centres of the solid intervals of one cell, in the documented order.
void cellFaces(const StackGrid& grid, std::uint64_t cell, MaterialId iso,
               std::vector<FacePoint>& out) {
    const Grid2D& g = grid.grid();
    const CellIndex ci = g.cellIndex(cell);
    const double cx = g.centreX(ci.i), cy = g.centreY(ci.j);
    const StackView s = grid.stack(cell);
    struct Side {
        int di, dj;
        double fx, fy;
    };
    const std::array<Side, 4> sides{{{-1, 0, cx - 0.5 * g.dx, cy},
                                     {1, 0, cx + 0.5 * g.dx, cy},
                                     {0, -1, cx, cy - 0.5 * g.dy},
                                     {0, 1, cx, cy + 0.5 * g.dy}}};
    auto bottomOf = [&](std::size_t k) { return k ? double(s.top[k - 1]) : 0.0; };
    for (std::size_t k = 0; k < s.size(); ++k) {
        const MaterialId m = s.material[k];
        const double lo = bottomOf(k), hi = double(s.top[k]);
        // A zero-thickness interval (non-canonical input) has no cuboid and no faces.
        if (m == iso || m == kUnknownMaterial || !(hi > lo))
            continue;
        std::size_t kb = k;
        while (kb > 0 && !(double(s.top[kb - 1]) > bottomOf(kb - 1)))
            --kb;
        const MaterialId below = kb ? s.material[kb - 1] : kUnknownMaterial;
        if (below == iso)
            out.push_back({cx, cy, lo});
        for (const Side& d : sides) {
            const std::int64_t ni = std::int64_t(ci.i) + d.di, nj = std::int64_t(ci.j) + d.dj;
            const bool inside = ni >= 0 && nj >= 0 && ni < g.nx && nj < g.ny;
            if (!inside) {
                if (iso == kUnknownMaterial)
                    out.push_back({d.fx, d.fy, 0.5 * (lo + hi)});
                continue;
            }
            const StackView t = grid.stack(CellIndex{std::uint32_t(ni), std::uint32_t(nj)});
            // Walk the neighbour over (lo, hi], merging touching isomaterial runs; above its
            // last top the neighbour is unknown.
            std::size_t q = t.intervalAt(std::nextafter(lo, hi));
            double runLo = 0.0;
            bool inRun = false;
            double pos = lo;
            while (pos < hi) {
                const double end = q < t.size() ? std::min(hi, double(t.top[q])) : hi;
                const MaterialId tm = q < t.size() ? t.material[q] : kUnknownMaterial;
                if (!(end > pos)) { // a zero-thickness neighbour interval touches nothing
                    ++q;
                    continue;
                }
                if (tm == iso && !inRun) {
                    runLo = pos;
                    inRun = true;
                } else if (tm != iso && inRun) {
                    out.push_back({d.fx, d.fy, 0.5 * (runLo + pos)});
                    inRun = false;
                }
                pos = end;
                if (q < t.size())
                    ++q;
            }
            if (inRun)
                out.push_back({d.fx, d.fy, 0.5 * (runLo + hi)});
        }
        std::size_t ka = k + 1;
        while (ka < s.size() && !(double(s.top[ka]) > hi))
            ++ka;
        const MaterialId above = ka < s.size() ? s.material[ka] : kUnknownMaterial;
        if (above == iso)
            out.push_back({cx, cy, hi});
    }
}

double checkedSize(std::optional<double> v, double fallback, const char* what) {
    const double s = v.value_or(fallback);
    if (!(std::isfinite(s) && s > 0.0)) {
        std::ostringstream msg;
        msg << "The normals kernel cell " << what << " is " << s
            << "; give a finite size greater than 0.";
        throw ValueError(msg.str());
    }
    return s;
}

} // namespace

double defaultKernelDz(const StackGrid& grid) {
    if (grid.voxelSource() && grid.voxelSource()->dz > 0.0)
        return grid.voxelSource()->dz;
    std::vector<float> thick;
    thick.reserve(std::size_t(grid.intervalCount()));
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        const StackView s = grid.stack(c);
        for (std::size_t k = 0; k < s.size(); ++k) {
            const float t = s.top[k] - (k ? s.top[k - 1] : 0.0f);
            if (t > 0.0f)
                thick.push_back(t);
        }
    }
    if (thick.empty())
        return 1.0;
    auto mid = thick.begin() + std::ptrdiff_t(thick.size() / 2);
    std::nth_element(thick.begin(), mid, thick.end());
    return double(*mid);
}

IsosurfaceNormals isosurfaceNormals(const StackGrid& grid, MaterialId isomaterial,
                                    const NormalsOptions& options) {
    const std::uint32_t n = options.kernelSize;
    if (n < 3 || n % 2 == 0 || n > 255) {
        std::ostringstream msg;
        msg << "The normals kernel size is " << n
            << "; give an odd number of cells from 3 to 255 (e.g. 3, 5, 7).";
        throw ValueError(msg.str());
    }
    if (!grid.materials().contains(isomaterial)) {
        std::ostringstream msg;
        msg << "The isomaterial id " << isomaterial << " is not in the model's material table of "
            << grid.materials().size() << " materials.";
        throw ValueError(msg.str());
    }
    const Grid2D& g = grid.grid();
    NormalsOptions opt = options;
    if (!opt.cellDzM)
        opt.cellDzM = defaultKernelDz(grid);
    const Kernel kernel = makeKernel(int(n), checkedSize(opt.cellDxM, g.dx, "width dx"),
                                     checkedSize(opt.cellDyM, g.dy, "width dy"),
                                     checkedSize(opt.cellDzM, 0.0, "height dz"));

    const std::uint64_t cells = grid.cellCount();
    const unsigned threads =
        options.threads ? options.threads : unsigned(std::max(1, omp_get_max_threads()));
    // Fixed chunks, concatenated in chunk order: the point order is independent of threads.
    const std::uint64_t per =
        std::max<std::uint64_t>(64, (cells + threads * 16 - 1) / (threads * 16));
    const std::int64_t nchunks = std::int64_t((cells + per - 1) / per);
    struct Chunk {
        std::vector<Point3> points;
        std::vector<double> values;
        std::uint64_t zero = 0;
    };
    std::vector<Chunk> chunks(static_cast<std::size_t>(nchunks));
    const double zBase = grid.zBase();

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (nchunks > 1)
    for (std::int64_t p = 0; p < nchunks; ++p) {
        Chunk& ch = chunks[std::size_t(p)];
        std::vector<FacePoint> faces;
        const auto end = std::min<std::uint64_t>(cells, std::uint64_t(p + 1) * per);
        for (auto c = std::uint64_t(p) * per; c < end; ++c) {
            faces.clear();
            cellFaces(grid, c, isomaterial, faces);
            for (const FacePoint& f : faces) {
                const auto v = kernelSum(grid, kernel, f, isomaterial);
                const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                // Rounding leaves ~n^3 ulps where symmetric vectors cancel: that is zero.
                if (!(len > 1e-9)) {
                    ++ch.zero;
                    continue;
                }
                ch.points.push_back({f.x, f.y, zBase + f.h});
                ch.values.insert(ch.values.end(), {v[0] / len, v[1] / len, v[2] / len});
            }
        }
    }

    IsosurfaceNormals r;
    r.normals.srs = g.srs;
    r.normals.name = "normal";
    r.normals.unit = "";
    r.normals.components = 3;
    std::size_t total = 0;
    for (const Chunk& ch : chunks)
        total += ch.points.size();
    r.normals.points.reserve(total);
    r.normals.values.reserve(3 * total);
    for (Chunk& ch : chunks) {
        r.normals.points.insert(r.normals.points.end(), ch.points.begin(), ch.points.end());
        r.normals.values.insert(r.normals.values.end(), ch.values.begin(), ch.values.end());
        r.zeroVectorPoints += ch.zero;
    }
    return r;
}

IsosurfaceNormals isosurfaceNormals(const StackGrid& grid, std::string_view isomaterial,
                                    const NormalsOptions& options) {
    return isosurfaceNormals(grid, resolveMaterial(grid.materials(), isomaterial), options);
}

} // namespace strata::algebra
