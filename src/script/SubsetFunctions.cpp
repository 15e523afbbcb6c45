// Subset operators: section, slice, clip, surface.

#include "Builtins.hpp"

#include "strata/algebra/Subset.hpp"

namespace strata::script::detail {

namespace {
const ParamSpec kModel = param("model", kStacksT, "the model");
} // namespace

void addSubsetFunctions(FunctionRegistry& r) {
    const std::string group = "subset";
    r.add(declare(
        "section", group,
        {kModel, param("from", kPointT, "start of the section line (x, y), SRS units"),
         param("to", kPointT, "end of the section line (x, y)"),
         option("through", kListT, Value::list({}), "[]",
                "points (x, y) the line passes between from and to, in order"),
         option("step", kNumberT, Value::number(0), "half a cell",
                "column width along the line, SRS units"),
         option("dz", kNumberT, Value::number(0), "the finest interval", "row height, metres")},
        kImageT, "Vertical cross section along a line: the material at every distance and height.",
        "x = section(m, from = (98050, 486050), to = (105950, 491950))", [](const CallArgs& a) {
            std::vector<field::MapPoint> path{mapPointArg(a, "from")};
            for (const auto& v : a["through"].asList()) {
                if (v.type() != Type::Point || v.asPoint().size() != 2)
                    a.fail("through", "through must list map points (x, y)");
                path.push_back({v.asPoint()[0], v.asPoint()[1]});
            }
            path.push_back(mapPointArg(a, "to"));
            algebra::SectionOptions o;
            o.stepM = a.given("step") ? finiteArg(a, "step", true) : 0.0;
            o.dzM = a.given("dz") ? finiteArg(a, "dz", true) : 0.0;
            return Value::image(algebra::section(a["model"].asStacks(), path, o));
        }));
    r.add(declare("slice", group, {kModel, param("height", kNumberT, "height, metres above datum")},
                  kImageT, "Horizontal slice: the material at one height in every cell.",
                  "h = slice(m, -5)", [](const CallArgs& a) {
                      return Value::image(
                          algebra::slice(a["model"].asStacks(), finiteArg(a, "height")));
                  }));
    r.add(declare("clip", group,
                  {kModel,
                   param("min", kPointT, "lowest corner (xmin, ymin, zmin): SRS units, metres"),
                   param("max", kPointT, "highest corner (xmax, ymax, zmax)")},
                  kStacksT,
                  "The part of the model inside a box: the cells whose centres are inside, their "
                  "intervals cut at zmin and zmax.",
                  "c = clip(m, min = (98000, 486000, -20), max = (100000, 488000, 5))",
                  [](const CallArgs& a) {
                      const auto& lo = a["min"].asPoint();
                      const auto& hi = a["max"].asPoint();
                      if (lo.size() != 3)
                          a.fail("min", "min must be (xmin, ymin, zmin)");
                      if (hi.size() != 3)
                          a.fail("max", "max must be (xmax, ymax, zmax)");
                      algebra::ClipBox box{lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
                      return Value::stacks(algebra::clip(a["model"].asStacks(), box));
                  }));
    r.add(declare(
        "surface", group,
        {kModel, param("material", kStringT | kListT, "a material, or a list of them (union)"),
         option("kind", kStringT, Value::string("top"), "\"top\"",
                "top, base (metres above datum) or thickness (metres)")},
        kRasterT,
        "Horizon map of a material: its highest top, lowest base or total thickness per "
        "cell (no value where it is absent).",
        "save(surface(m, \"klei\", \"top\"), out + \"/klei_top.tif\")", [](const CallArgs& a) {
            auto kind = choiceArg(a, "kind", {"top", "base", "thickness"});
            auto k = kind == "top"    ? algebra::SurfaceKind::Top
                     : kind == "base" ? algebra::SurfaceKind::Base
                                      : algebra::SurfaceKind::Thickness;
            std::vector<std::string> materials =
                a["material"].type() == Type::String
                    ? std::vector<std::string>{a["material"].asString()}
                    : stringListArg(a, "material");
            return Value::raster(atArgument(a, "material", [&] {
                return algebra::surface(a["model"].asStacks(), materials, k);
            }));
        }));
}

} // namespace strata::script::detail
