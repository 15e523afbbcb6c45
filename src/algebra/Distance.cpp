#include "strata/algebra/Distance.hpp"

#include "AlgebraDetail.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <string>

namespace strata::algebra {

namespace {

// Below this many intervals a parallel region costs more than it saves.
constexpr std::uint64_t kParallelIntervals = 4096;

field::PointField emptyField(const StackGrid& model) {
    field::PointField f;
    f.srs = model.grid().srs;
    f.name = "distance";
    f.unit = "m";
    f.components = 1;
    return f;
}

} // namespace

std::vector<Point3> representativePoints(const StackGrid& model) {
    std::vector<Point3> points(model.intervalCount());
    const Grid2D& g = model.grid();
    const double zb = model.zBase();
    const auto cells = std::int64_t(model.cellCount());
#pragma omp parallel for schedule(dynamic, 1024) if (model.intervalCount() > kParallelIntervals)
    for (std::int64_t c = 0; c < cells; ++c) {
        const auto ij = g.cellIndex(std::uint64_t(c));
        const double x = g.centreX(ij.i), y = g.centreY(ij.j);
        const std::uint64_t b = model.offsets()[std::uint64_t(c)];
        const auto s = model.stack(std::uint64_t(c));
        double bottom = 0.0;
        for (std::size_t k = 0; k < s.size(); ++k) {
            const double top = double(s.top[k]);
            points[b + k] = {x, y, zb + 0.5 * (bottom + top)};
            bottom = top;
        }
    }
    return points;
}

field::PointField distanceToPoint(const StackGrid& model, const Point3& target,
                                  const DistanceOptions& options) {
    if (!std::isfinite(target.x) || !std::isfinite(target.y) || !std::isfinite(target.z))
        throw ValueError("distance to a position: the position (" + shortestDecimal(target.x) +
                         ", " + shortestDecimal(target.y) + ", " + shortestDecimal(target.z) +
                         ") is not finite; give x, y in the model's SRS and z in metres");
    detail::requireMetricHorizontal(model.grid(), "distance to a position");
    auto f = emptyField(model);
    f.points = representativePoints(model);
    f.values.resize(f.points.size());
    const auto n = std::int64_t(f.points.size());
#pragma omp parallel for num_threads(detail::threadCount(options.threads)) if (f.points.size() >   \
                                                                               kParallelIntervals)
    for (std::int64_t k = 0; k < n; ++k) {
        const Point3& p = f.points[std::size_t(k)];
        const double dx = p.x - target.x, dy = p.y - target.y, dz = p.z - target.z;
        f.values[std::size_t(k)] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return f;
}

field::PointField distanceToMaterial(const StackGrid& model, MaterialId material,
                                     const DistanceOptions& options) {
    if (material == kUnknownMaterial)
        throw ValueError("distance to a material: the unknown material fills all space outside "
                         "the model, so the distance to it is not defined; name a material");
    if (!model.materials().contains(material))
        throw ValueError("distance to a material: material id " + std::to_string(material) +
                         " is not in the model's table of " +
                         std::to_string(model.materials().size()) + " materials");
    detail::requireMetricHorizontal(model.grid(), "distance to a material");
    const MaterialDistanceIndex index(model, material);
    if (index.isEmpty())
        throw ValueError("distance to a material: the model has no interval of \"" +
                         model.materials().at(material).name +
                         "\", so there is nothing to measure the distance to; check the "
                         "material name or use a model that contains it");
    auto f = emptyField(model);
    f.points = representativePoints(model);
    f.values.resize(f.points.size());
    const auto n = std::int64_t(f.points.size());
    // Queries cost unequal amounts (near or far from the material): dynamic chunks.
#pragma omp parallel for schedule(dynamic, 256)                                                    \
    num_threads(detail::threadCount(options.threads)) if (f.points.size() > 256)
    for (std::int64_t k = 0; k < n; ++k)
        f.values[std::size_t(k)] = index.distance(f.points[std::size_t(k)]);
    return f;
}

StackGrid withIntervalColumn(const StackGrid& model, const field::PointField& values,
                             const DistanceOptions& options) {
    if (values.components != 1 || values.values.size() != model.intervalCount() ||
        values.points.size() != model.intervalCount())
        throw ValueError("a property column needs one scalar per interval: the field \"" +
                         values.name + "\" has " + std::to_string(values.points.size()) +
                         " points of " + std::to_string(values.components) +
                         " components for a model of " + std::to_string(model.intervalCount()) +
                         " intervals; compute the field on this model");
    if (values.name.empty())
        throw ValueError("a property column needs a name, but the field has none; name it "
                         "(e.g. \"distance\")");
    return detail::withColumn(
        model, {values.name, values.unit},
        [&](std::uint64_t, std::uint64_t first, std::span<float> out) {
            for (std::size_t k = 0; k < out.size(); ++k) out[k] = float(values.values[first + k]);
        },
        detail::threadCount(options.threads));
}

} // namespace strata::algebra
