#include "strata/algebra/PropertyOps.hpp"

#include "Relabel.hpp"
#include "strata/algebra/MaterialRef.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace strata::algebra {

namespace {

// Rebuilds the grid with one column's known values transformed; through the builder, since
// equal values after the transform (e.g. a factor 0) make neighbours mergeable.
StackGrid transformColumn(const StackGrid& grid, std::size_t column,
                          const std::function<float(float)>& f,
                          const std::optional<std::string>& unit = std::nullopt) {
    StackBuildSpec spec = specLike(grid);
    if (unit)
        spec.properties[column].unit = *unit;
    const auto flags = grid.cellFlags();
    const auto& offsets = grid.offsets();
    const auto tops = grid.tops();
    const auto materials = grid.materialIds();
    const auto& columns = grid.properties();
    auto result = buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        thread_local std::vector<float> values;
        values.resize(columns.size());
        for (auto k = offsets[cell]; k < offsets[cell + 1]; ++k) {
            for (std::size_t p = 0; p < columns.size(); ++p)
                values[p] = columns[p].values[k];
            if (materials[k] != kUnknownMaterial)
                values[column] = f(values[column]);
            sink.push(materials[k], tops[k], values);
        }
        if (!flags.empty())
            sink.setFlags(flags[cell]);
    });
    result.setVoxelSource(grid.voxelSource());
    return result;
}

void requireFinite(double value, const char* what, std::string_view operation) {
    if (!std::isfinite(value))
        throw ValueError(std::string(operation) + ": the " + what + " is " +
                         shortestDecimal(value) + "; give a finite number");
}

} // namespace

StackGrid scaleProperty(const StackGrid& grid, std::string_view property, double factor,
                        std::optional<std::string> unit) {
    const auto c = detail::propertyIndex(grid, property, "scaleProperty");
    requireFinite(factor, "factor", "scaleProperty");
    return transformColumn(
        grid, c, [factor](float v) { return float(double(v) * factor); }, unit);
}

StackGrid offsetProperty(const StackGrid& grid, std::string_view property, double offset) {
    const auto c = detail::propertyIndex(grid, property, "offsetProperty");
    requireFinite(offset, "offset", "offsetProperty");
    return transformColumn(grid, c, [offset](float v) { return float(double(v) + offset); });
}

StackGrid classifyProperty(const StackGrid& grid, std::string_view property,
                           const std::vector<double>& thresholds,
                           const std::vector<std::string>& classNames) {
    const auto c = detail::propertyIndex(grid, property, "classifyProperty");
    for (std::size_t t = 0; t < thresholds.size(); ++t) {
        requireFinite(thresholds[t], "threshold", "classifyProperty");
        if (t && !(thresholds[t] > thresholds[t - 1]))
            throw ValueError("classifyProperty: threshold " + std::to_string(t + 1) + " (" +
                             shortestDecimal(thresholds[t]) + ") is not above the one before (" +
                             shortestDecimal(thresholds[t - 1]) +
                             "); thresholds must strictly increase");
    }
    if (classNames.size() != thresholds.size() + 1)
        throw ValueError("classifyProperty: " + std::to_string(thresholds.size()) +
                         " thresholds make " + std::to_string(thresholds.size() + 1) +
                         " classes but " + std::to_string(classNames.size()) +
                         " class names were given; give one name per class");
    MaterialTable extended = grid.materials();
    std::vector<MaterialId> classId;
    for (const auto& name : classNames)
        classId.push_back(findOrAddMaterial(extended, name));
    std::vector<std::size_t> keep;
    for (std::size_t p = 0; p < grid.properties().size(); ++p)
        if (p != c)
            keep.push_back(p);
    const auto materials = grid.materialIds();
    const auto& values = grid.properties()[c].values;
    return detail::buildRelabelled(grid, extended, keep, [&](std::uint64_t k) -> MaterialId {
        const double v = values[k];
        if (materials[k] == kUnknownMaterial || std::isnan(v))
            return kUnknownMaterial;
        const auto cls =
            std::upper_bound(thresholds.begin(), thresholds.end(), v) - thresholds.begin();
        return classId[std::size_t(cls)];
    });
}

} // namespace strata::algebra
