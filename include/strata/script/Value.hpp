#pragma once
/// @file Value.hpp
/// @brief The values of map-algebra scripts and their types.

#include "strata/core/StackGrid.hpp"
#include "strata/field/GridRaster.hpp"
#include "strata/field/PointField.hpp"
#include "strata/field/ZoneTable.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace strata::script {

struct Expr;

/// The type of a script value; bits, so a parameter can accept several (a TypeSet).
enum class Type : std::uint32_t {
    Nothing = 1u << 0,   ///< no value (what save() and print() return)
    Number = 1u << 1,    ///< a double
    String = 1u << 2,    ///< text; also how materials are named
    Bool = 1u << 3,      ///< true or false
    Point = 1u << 4,     ///< (x, y) or (x, y, z): SRS units, z metres above datum
    List = 1u << 5,      ///< [v, ...]
    Dict = 1u << 6,      ///< {"key": v, ...}, keys are strings, kept in script order
    Stacks = 1u << 7,    ///< a StackGrid (SBRT model)
    Points = 1u << 8,    ///< a field::PointField (values at points)
    Raster = 1u << 9,    ///< a field::ScalarRaster (2-D map of numbers)
    Image = 1u << 10,    ///< a field::MaterialRaster (slice or section of materials)
    Zones = 1u << 11,    ///< the stacks and table of a zonal operation
    Rule = 1u << 12,     ///< an expression over per-piece materials a, b, ... (unevaluated)
    Material = 1u << 13, ///< a per-piece material inside a rule (a, b, ...)
};

/// A set of types (bits of Type).
using TypeSet = std::uint32_t;

/// The bit of one type.
constexpr TypeSet bit(Type t) { return static_cast<TypeSet>(t); }
/// Every type a value can have outside rules.
constexpr TypeSet kAnyValue = (bit(Type::Zones) << 1) - 1;

/// The name of a type as scripts and messages spell it ("stacks", "number").
const char* typeName(Type type);
/// "number", "stacks or raster", "number, string or bool".
std::string typeSetName(TypeSet types);

/// The result of a zonal operation: the zone stacks with a "percent" column, and the table.
struct ZoneResult {
    StackGrid stacks;       ///< zones with the percentage on every interval in a zone
    field::ZoneTable table; ///< one row per zone
};

/// A point literal: 2 or 3 coordinates.
struct PointValue {
    std::vector<double> coords; ///< x, y (SRS units) and optionally z (metres above datum)
    friend bool operator==(const PointValue&, const PointValue&) = default;
};

struct Value;
/// A list value.
using ValueList = std::vector<Value>;
/// A dictionary value, in script order.
using ValueDict = std::vector<std::pair<std::string, Value>>;

/// A script value. Big data is shared, so assigning a model to a second variable is cheap.
struct Value {
    /// The alternatives, in the order of their index.
    using Data =
        std::variant<std::monostate, double, std::string, bool, PointValue,
                     std::shared_ptr<const ValueList>, std::shared_ptr<const ValueDict>,
                     std::shared_ptr<const StackGrid>, std::shared_ptr<const field::PointField>,
                     std::shared_ptr<const field::ScalarRaster>,
                     std::shared_ptr<const field::MaterialRaster>,
                     std::shared_ptr<const ZoneResult>, const Expr*>;
    Data data; ///< the value

    Value() = default;
    /// A value holding `d`.
    explicit Value(Data d) : data(std::move(d)) {}
    /// A number.
    static Value number(double v) { return Value{Data{v}}; }
    /// A string.
    static Value string(std::string v) { return Value{Data{std::move(v)}}; }
    /// A bool.
    static Value boolean(bool v) { return Value{Data{v}}; }
    /// A point.
    static Value point(std::vector<double> coords) {
        return Value{Data{PointValue{std::move(coords)}}};
    }
    /// A list.
    static Value list(ValueList v) {
        return Value{Data{std::make_shared<const ValueList>(std::move(v))}};
    }
    /// A dictionary.
    static Value dict(ValueDict v) {
        return Value{Data{std::make_shared<const ValueDict>(std::move(v))}};
    }
    /// Stacks.
    static Value stacks(StackGrid g) {
        return Value{Data{std::make_shared<const StackGrid>(std::move(g))}};
    }
    /// A point field.
    static Value points(field::PointField f) {
        return Value{Data{std::make_shared<const field::PointField>(std::move(f))}};
    }
    /// A scalar raster.
    static Value raster(field::ScalarRaster r) {
        return Value{Data{std::make_shared<const field::ScalarRaster>(std::move(r))}};
    }
    /// A material image.
    static Value image(field::MaterialRaster r) {
        return Value{Data{std::make_shared<const field::MaterialRaster>(std::move(r))}};
    }
    /// A zonal result.
    static Value zones(ZoneResult z) {
        return Value{Data{std::make_shared<const ZoneResult>(std::move(z))}};
    }
    /// A rule (the expression stays owned by the Program).
    static Value rule(const Expr* e) { return Value{Data{e}}; }

    /// The type of the value.
    Type type() const;
    /// True unless the value is nothing.
    bool hasValue() const { return data.index() != 0; }
    /// The number (the caller checked the type).
    double asNumber() const { return std::get<double>(data); }
    /// The string.
    const std::string& asString() const { return std::get<std::string>(data); }
    /// The bool.
    bool asBool() const { return std::get<bool>(data); }
    /// The point's coordinates.
    const std::vector<double>& asPoint() const { return std::get<PointValue>(data).coords; }
    /// The list.
    const ValueList& asList() const { return *std::get<std::shared_ptr<const ValueList>>(data); }
    /// The dictionary.
    const ValueDict& asDict() const { return *std::get<std::shared_ptr<const ValueDict>>(data); }
    /// The stacks.
    const StackGrid& asStacks() const { return *std::get<std::shared_ptr<const StackGrid>>(data); }
    /// The point field.
    const field::PointField& asPoints() const {
        return *std::get<std::shared_ptr<const field::PointField>>(data);
    }
    /// The scalar raster.
    const field::ScalarRaster& asRaster() const {
        return *std::get<std::shared_ptr<const field::ScalarRaster>>(data);
    }
    /// The material image.
    const field::MaterialRaster& asImage() const {
        return *std::get<std::shared_ptr<const field::MaterialRaster>>(data);
    }
    /// The zonal result.
    const ZoneResult& asZones() const { return *std::get<std::shared_ptr<const ZoneResult>>(data); }
    /// The rule's expression.
    const Expr& asRule() const { return *std::get<const Expr*>(data); }
};

/// A one-line description for print() and messages: `42`, `"klei"`, `stacks: 80 x 60 cells,
/// 1234 intervals, 9 materials`.
std::string describeValue(const Value& value);

} // namespace strata::script
