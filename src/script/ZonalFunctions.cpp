// Zonal and global operators: zonal_percent, distance, add_column.

#include "Builtins.hpp"

#include "strata/algebra/Distance.hpp"
#include "strata/algebra/Zonal.hpp"

namespace strata::script::detail {

void addZonalFunctions(FunctionRegistry& r) {
    r.add(declare(
        "zonal_percent", "zonal and global",
        {param("model", kStacksT, "the model whose material is measured"),
         param("zones", kStacksT | kRasterT,
               "zones: a congruent stack field (its materials are the zones) or a raster of "
               "zone numbers on the model's grid"),
         param("material", kStringT, "the material whose share is measured")},
        kZonesT,
        "Percentage (0-100) of a material in every zone, of the zone's known volume; the "
        "result holds the zone stacks with a 'percent' column and the table zone, code, "
        "percent, volume_m3, zone_volume_m3.",
        "z = zonal_percent(m, units, \"zand fijn\")", [](const CallArgs& a) {
            const auto& model = a["model"].asStacks();
            MaterialId material = materialArg(a, "material", model.materials());
            algebra::ZonalOptions o;
            o.threads = a.context().threads;
            const auto& zones = a["zones"];
            auto res = zones.type() == Type::Stacks
                           ? algebra::zonalPercentage(model, material, zones.asStacks(), o)
                           : algebra::zonalPercentage(model, material, zones.asRaster(), o);
            return Value::zones(ZoneResult{std::move(res.field), std::move(res.table)});
        }));
    r.add(declare(
        "distance", "zonal and global",
        {param("model", kStacksT, "the model whose intervals are measured from"),
         param("to", kPointT | kStringT,
               "a position (x, y, z): SRS units and metres above datum, or a material name")},
        kPointsT,
        "Euclidean distance (m) from every interval's centre to a position or to the nearest "
        "interval of a material (0 inside it): one value per interval.",
        "d = distance(m, \"klei\")", [](const CallArgs& a) {
            const auto& model = a["model"].asStacks();
            algebra::DistanceOptions o;
            o.threads = a.context().threads;
            const auto& to = a["to"];
            if (to.type() == Type::String)
                return Value::points(
                    algebra::distanceToMaterial(model, materialArg(a, "to", model.materials()), o));
            const auto& c = to.asPoint();
            if (c.size() != 3)
                a.fail("to", "a position needs x, y and z: (x, y, z), z in metres above datum");
            return Value::points(algebra::distanceToPoint(model, {c[0], c[1], c[2]}, o));
        }));
    r.add(declare(
        "add_column", "zonal and global",
        {param("model", kStacksT, "the model"),
         param("values", kPointsT, "one value per interval of the model, e.g. from distance()")},
        kStacksT,
        "The model with a per-interval field as a property column named after it (e.g. "
        "'distance', m), for rules such as a.distance < 100.",
        "md = add_column(m, distance(m, \"klei\"))", [](const CallArgs& a) {
            algebra::DistanceOptions o;
            o.threads = a.context().threads;
            return Value::stacks(
                algebra::withIntervalColumn(a["model"].asStacks(), a["values"].asPoints(), o));
        }));
}

} // namespace strata::script::detail
