// Focal operators: normals, flood.

#include "Builtins.hpp"

#include "strata/algebra/Flood.hpp"
#include "strata/algebra/Normals.hpp"

namespace strata::script::detail {

void addFocalFunctions(FunctionRegistry& r) {
    r.add(declare(
        "normals", "focal",
        {param("model", kStacksT, "the model"),
         param("isomaterial", kStringT, "the material the surface faces, e.g. air or water"),
         option("kernel", kNumberT, Value::number(5), "5",
                "kernel cells per edge (odd, >= 3) of the n x n x n Moore kernel")},
        kPointsT,
        "Unit normals of the isosurface against a material at the centres of the faces "
        "touching it, pointing into it (thesis 4.5.2).",
        "n = normals(m, \"water\", kernel = 5)", [](const CallArgs& a) {
            const auto& model = a["model"].asStacks();
            algebra::NormalsOptions o;
            o.kernelSize = std::uint32_t(integerArg(a, "kernel", 3, 101));
            if (o.kernelSize % 2 == 0)
                a.fail("kernel", "kernel must be odd (3, 5, 7, ...)");
            o.threads = a.context().threads;
            return Value::points(algebra::isosurfaceNormals(
                                     model, materialArg(a, "isomaterial", model.materials()), o)
                                     .normals);
        }));
    r.add(declare(
        "flood", "focal",
        {param("model", kStacksT, "the model"),
         option("rain", kNumberT, Value::number(0.1), "0.1",
                "water depth added on every ground cell, metres"),
         option("water", kStringT, Value::string("water"), "\"water\"",
                "material of the water (added if new)"),
         option("ground", kListT, Value::list({}), "[] (all but water and air)",
                "ground materials"),
         option("tolerance", kNumberT, Value::number(1e-4), "0.0001",
                "stop when the largest transfer is below this, metres"),
         option("max_iterations", kNumberT, Value::number(10000), "10000", "iteration cap"),
         option("neighbours", kNumberT, Value::number(4), "4", "4 or 8 neighbours"),
         option("boundary", kStringT, Value::string("closed"), "\"closed\"",
                "closed (a wall) or open (water drains out at the grid edge)")},
        kStacksT,
        "Flooding / drainage simulation (thesis figure 4.4): water on the ground moves to lower "
        "neighbours until balance; the result has the water as top intervals.",
        "f = flood(m, rain = 0.5, boundary = \"open\")", [](const CallArgs& a) {
            algebra::FloodOptions o;
            o.water = a["water"].asString();
            o.ground = stringListArg(a, "ground");
            o.rainM = finiteArg(a, "rain");
            o.toleranceM = finiteArg(a, "tolerance", true);
            o.maxIterations = std::uint32_t(integerArg(a, "max_iterations", 1, 100000000));
            auto n = integerArg(a, "neighbours", 4, 8);
            if (n != 4 && n != 8)
                a.fail("neighbours", "neighbours must be 4 or 8");
            o.neighbours =
                n == 4 ? algebra::FloodNeighbours::Four : algebra::FloodNeighbours::Eight;
            o.boundary = choiceArg(a, "boundary", {"closed", "open"}) == "closed"
                             ? algebra::FloodBoundary::Closed
                             : algebra::FloodBoundary::Open;
            o.threads = a.context().threads;
            return Value::stacks(algebra::flood(a["model"].asStacks(), o).grid);
        }));
}

} // namespace strata::script::detail
