// Generalization and geometrical transformations: generalize, translate, rotate, mirror,
// reproject.

#include "Builtins.hpp"

#include "strata/algebra/Generalize.hpp"
#include "strata/algebra/GeometricTransform.hpp"
#include "strata/util/Error.hpp"

namespace strata::script::detail {

namespace {
const ParamSpec kModel = param("model", kStacksT, "the model");
} // namespace

void addTransformFunctions(FunctionRegistry& r) {
    r.add(declare(
        "generalize", "generalization and transformation",
        {kModel,
         option("factor", kNumberT, Value::number(2), "2",
                "input cells per output cell along x and y, a whole number >= 1"),
         option("factor_y", kNumberT, Value(), "factor",
                "input cells per output cell along y, if different"),
         option("rule", kStringT, Value::string("majority"), "\"majority\"",
                "how a material is chosen: majority (the largest share at each height; "
                "properties are thickness-weighted means)")},
        kStacksT,
        "Level of detail: a coarser grid of factor x factor cells, the majority material at "
        "every height; makes models of different resolution congruent.",
        "g = generalize(m, factor = 2, rule = \"majority\")", [](const CallArgs& a) {
            choiceArg(a, "rule", {"majority"});
            algebra::LodSpec spec;
            spec.factorX = std::uint32_t(integerArg(a, "factor", 1, 1 << 20));
            spec.factorY = a.given("factor_y")
                               ? std::uint32_t(integerArg(a, "factor_y", 1, 1 << 20))
                               : spec.factorX;
            spec.threads = a.context().threads;
            return Value::stacks(algebra::generalize(a["model"].asStacks(), spec).grid);
        }));
    r.add(declare(
        "translate", "generalization and transformation",
        {kModel, option("dx", kNumberT, Value::number(0), "0", "shift along x, SRS units"),
         option("dy", kNumberT, Value::number(0), "0", "shift along y, SRS units"),
         option("dz", kNumberT, Value::number(0), "0", "shift up, metres")},
        kStacksT, "The model moved by (dx, dy, dz), exactly.",
        "t = translate(m, dx = 1000, dz = -2.5)", [](const CallArgs& a) {
            return Value::stacks(algebra::translate(a["model"].asStacks(), finiteArg(a, "dx"),
                                                    finiteArg(a, "dy"), finiteArg(a, "dz"),
                                                    a.context().threads));
        }));
    r.add(declare("rotate", "generalization and transformation",
                  {kModel,
                   option("degrees", kNumberT, Value::number(90), "90",
                          "counter-clockwise turn: a multiple of 90 degrees"),
                   option("pivot", kStringT, Value::string("centre"), "\"centre\"",
                          "centre (of the grid) or origin (0, 0 of the SRS)")},
                  kStacksT, "The model turned by a multiple of 90 degrees, exactly.",
                  "r90 = rotate(m, degrees = 90)", [](const CallArgs& a) {
                      auto deg = integerArg(a, "degrees", -36000, 36000);
                      if (deg % 90 != 0)
                          a.fail("degrees", "degrees must be a multiple of 90");
                      auto pivot = choiceArg(a, "pivot", {"centre", "origin"}) == "centre"
                                       ? algebra::RotationPivot::GridCentre
                                       : algebra::RotationPivot::SrsOrigin;
                      return Value::stacks(algebra::rotate90(a["model"].asStacks(), int(deg / 90),
                                                             pivot, a.context().threads));
                  }));
    r.add(declare(
        "mirror", "generalization and transformation",
        {kModel, option("axis", kStringT, Value::string("x"), "\"x\"",
                        "x (reverse the columns, east-west) or y (the rows, north-south)")},
        kStacksT, "The model mirrored about its centre line, exactly.",
        "mx = mirror(m, axis = \"x\")", [](const CallArgs& a) {
            auto axis = choiceArg(a, "axis", {"x", "y"}) == "x" ? algebra::MirrorAxis::X
                                                                : algebra::MirrorAxis::Y;
            return Value::stacks(algebra::mirror(a["model"].asStacks(), axis, a.context().threads));
        }));
    r.add(declare(
        "reproject", "generalization and transformation",
        {kModel, param("srs", kStringT, "target SRS, e.g. \"EPSG:32631\""),
         option("cell_size", kNumberT, Value(), "about the same cell area",
                "output cell size, target SRS units")},
        kStacksT,
        "The model on a grid of another SRS, each cell taking the stack nearest its centre.",
        "u = reproject(m, \"EPSG:32631\", cell_size = 100)", [](const CallArgs& a) {
            auto target = [&] {
                try {
                    return srs::Srs::parse(a["srs"].asString());
                } catch (const Error& e) {
                    a.fail("srs", e.what());
                }
            }();
            algebra::ReprojectSpec spec;
            if (a.given("cell_size"))
                spec.cellSize = finiteArg(a, "cell_size", true);
            spec.threads = a.context().threads;
            return Value::stacks(algebra::reproject(a["model"].asStacks(), target, spec));
        }));
}

} // namespace strata::script::detail
