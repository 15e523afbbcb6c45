// Types and descriptions of script values.

#include "strata/script/Value.hpp"

#include "strata/util/Text.hpp"

namespace strata::script {

const char* typeName(Type type) {
    switch (type) {
    case Type::Nothing:
        return "nothing";
    case Type::Number:
        return "number";
    case Type::String:
        return "string";
    case Type::Bool:
        return "bool";
    case Type::Point:
        return "point";
    case Type::List:
        return "list";
    case Type::Dict:
        return "dict";
    case Type::Stacks:
        return "stacks";
    case Type::Points:
        return "points";
    case Type::Raster:
        return "raster";
    case Type::Image:
        return "image";
    case Type::Zones:
        return "zones";
    case Type::Rule:
        return "rule";
    case Type::Material:
        return "material";
    }
    return "?";
}

std::string typeSetName(TypeSet types) {
    if ((types & kAnyValue) == kAnyValue)
        return "any value";
    std::vector<const char*> names;
    for (TypeSet b = 1; b <= bit(Type::Material); b <<= 1)
        if (types & b)
            names.push_back(typeName(static_cast<Type>(b)));
    std::string s;
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (k)
            s += k + 1 == names.size() ? " or " : ", ";
        s += names[k];
    }
    return s.empty() ? "nothing" : s;
}

Type Value::type() const {
    static constexpr Type kByIndex[] = {
        Type::Nothing, Type::Number, Type::String, Type::Bool,  Type::Point, Type::List, Type::Dict,
        Type::Stacks,  Type::Points, Type::Raster, Type::Image, Type::Zones, Type::Rule};
    return kByIndex[data.index()];
}

namespace {
std::string gridText(const Grid2D& g) {
    return std::to_string(g.nx) + " x " + std::to_string(g.ny) + " cells";
}
} // namespace

std::string describeValue(const Value& v) {
    switch (v.type()) {
    case Type::Nothing:
        return "nothing";
    case Type::Number:
        return shortestDecimal(v.asNumber());
    case Type::String:
        return "\"" + v.asString() + "\"";
    case Type::Bool:
        return v.asBool() ? "true" : "false";
    case Type::Point: {
        std::string s = "(";
        for (std::size_t k = 0; k < v.asPoint().size(); ++k)
            s += (k ? ", " : "") + shortestDecimal(v.asPoint()[k]);
        return s + ")";
    }
    case Type::List: {
        std::string s = "[";
        for (std::size_t k = 0; k < v.asList().size(); ++k)
            s += (k ? ", " : "") + describeValue(v.asList()[k]);
        return s + "]";
    }
    case Type::Dict: {
        std::string s = "{";
        for (std::size_t k = 0; k < v.asDict().size(); ++k)
            s += (k ? ", \"" : "\"") + v.asDict()[k].first +
                 "\": " + describeValue(v.asDict()[k].second);
        return s + "}";
    }
    case Type::Stacks: {
        const auto& g = v.asStacks();
        std::string s = "stacks: " + gridText(g.grid()) + ", " + std::to_string(g.intervalCount()) +
                        " intervals, " + std::to_string(g.materials().size() - 1) + " materials";
        for (std::size_t k = 0; k < g.properties().size(); ++k)
            s += (k ? ", " : ", properties ") + g.properties()[k].name;
        return s;
    }
    case Type::Points: {
        const auto& f = v.asPoints();
        return "points: " + std::to_string(f.size()) + " points of " + f.name +
               (f.components == 3 ? " (vectors)" : "");
    }
    case Type::Raster: {
        const auto& r = v.asRaster();
        return "raster: " + gridText(r.grid) + " of " + r.name +
               (r.unit.empty() ? "" : " (" + r.unit + ")");
    }
    case Type::Image: {
        const auto& r = v.asImage();
        return std::string("image: ") +
               (r.plane == field::RasterPlane::Vertical ? "section" : "slice") + " of " +
               std::to_string(r.grid.nx) + " x " + std::to_string(r.grid.ny) + " pixels";
    }
    case Type::Zones: {
        const auto& z = v.asZones();
        return "zones: " + std::to_string(z.table.rows.size()) + " zones, share of " +
               z.table.material;
    }
    case Type::Rule:
        return "rule";
    case Type::Material:
        return "material";
    }
    return "?";
}

} // namespace strata::script
