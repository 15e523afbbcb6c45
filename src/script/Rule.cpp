// Rules compiled to a small node array, evaluated per piece or tabulated per material
// combination.

#include "strata/script/Rule.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/script/Checker.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <limits>
#include <optional>

namespace strata::script {

MergedMaterials mergeOperandMaterials(std::span<const MaterialTable* const> tables) {
    MergedMaterials m;
    if (tables.empty())
        return m;
    m.table = *tables[0];
    m.remap.resize(tables.size());
    for (std::size_t id = 0; id < tables[0]->size(); ++id)
        m.remap[0].push_back(MaterialId(id));
    for (std::size_t t = 1; t < tables.size(); ++t) {
        const auto& entries = tables[t]->entries();
        m.remap[t].assign(entries.size(), kUnknownMaterial);
        for (std::size_t id = 1; id < entries.size(); ++id) {
            const auto& mat = entries[id];
            std::optional<MaterialId> same;
            for (std::size_t r = 1; r < m.table.size() && !same; ++r)
                if (m.table.entries()[r].name == mat.name && m.table.entries()[r].code == mat.code)
                    same = MaterialId(r);
            m.remap[t][id] = same ? *same : m.table.add(mat);
        }
    }
    return m;
}

namespace {

enum class Op {
    Number,
    String,
    Bool,
    Operand,
    Property,
    Not,
    Negate,
    And,
    Or,
    Add,
    Sub,
    Mul,
    Div,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    In,
    NotIn,
    If,
    List
};

struct Node {
    Op op = Op::Number;
    double number = 0.0;
    bool boolean = false;
    std::uint32_t str = 0;     // String: index in the pool
    std::uint32_t operand = 0; // Operand, Property
    std::uint32_t column = 0;  // Property
    std::vector<std::uint32_t> kids;
    SourceLocation loc;
};

// A value while evaluating: a number, a string of the pool, a bool or an operand's material.
struct RV {
    enum Kind : std::uint8_t { Num, Str, Bool, Mat } kind = Num;
    std::uint32_t index = 0; // Str: pool index; Mat: operand
    MaterialId id = 0;       // Mat
    bool b = false;
    double num = 0.0;
};

} // namespace

struct CompiledRule::Impl {
    std::vector<Node> nodes; // the root is the last
    std::vector<std::string> strings;
    std::vector<std::vector<std::optional<MaterialId>>> stringIds; // per string, per operand
    std::vector<std::optional<MaterialId>> stringResult;           // per string
    std::vector<RuleOperand> operands;
    std::vector<std::vector<MaterialId>> remap;
    bool usesProperties = false;
    std::vector<MaterialId> table; // tabulated results, empty if not
    std::vector<std::size_t> strides;
    SourceLocation loc;

    std::uint32_t compile(const Expr& e, const std::map<std::string, Value>& vars) {
        Node n;
        n.loc = e.loc;
        switch (e.kind) {
        case ExprKind::Number:
            n.op = Op::Number, n.number = e.number;
            break;
        case ExprKind::String:
            n.op = Op::String, n.str = intern(e.text);
            break;
        case ExprKind::Bool:
            n.op = Op::Bool, n.boolean = e.boolean;
            break;
        case ExprKind::Name: {
            for (std::size_t k = 0; k < operands.size(); ++k)
                if (e.text == ruleOperandName(k)) {
                    n.op = Op::Operand, n.operand = std::uint32_t(k);
                    return push(std::move(n));
                }
            auto it = vars.find(e.text);
            if (it == vars.end())
                fail(e.loc, "unknown name '" + e.text + "' in a rule");
            const Value& v = it->second;
            if (v.type() == Type::Number)
                n.op = Op::Number, n.number = v.asNumber();
            else if (v.type() == Type::String)
                n.op = Op::String, n.str = intern(v.asString());
            else if (v.type() == Type::Bool)
                n.op = Op::Bool, n.boolean = v.asBool();
            else
                fail(e.loc, "a rule can use variables holding numbers, strings or bools");
            break;
        }
        case ExprKind::Member: {
            std::uint32_t obj = compile(*e.items[0], vars);
            if (nodes[obj].op != Op::Operand)
                fail(e.loc, "'." + e.text + "' needs a per-piece material on its left");
            n.op = Op::Property, n.operand = nodes[obj].operand;
            const auto& props = operands[n.operand].properties;
            std::size_t c = 0;
            while (c < props.size() && props[c] != e.text)
                ++c;
            if (c == props.size()) {
                auto near = closestMatch(e.text, props);
                std::string have;
                for (const auto& p : props)
                    have += (have.empty() ? "" : ", ") + p;
                fail(e.loc, "operand " + ruleOperandName(n.operand) + " has no property '" +
                                e.text + "'" + (near ? " (did you mean '" + *near + "'?)" : "") +
                                "; expected one of its property columns" +
                                (have.empty() ? " (it has none)" : ": " + have));
            }
            n.column = std::uint32_t(c);
            usesProperties = true;
            break;
        }
        case ExprKind::Unary:
            n.op = e.unary == UnaryOp::Not ? Op::Not : Op::Negate;
            n.kids.push_back(compile(*e.items[0], vars));
            break;
        case ExprKind::If:
            n.op = Op::If;
            for (const auto& item : e.items)
                n.kids.push_back(compile(*item, vars));
            break;
        case ExprKind::List:
            n.op = Op::List;
            for (const auto& item : e.items)
                n.kids.push_back(compile(*item, vars));
            break;
        case ExprKind::Binary: {
            static constexpr Op kOps[] = {Op::Add, Op::Sub, Op::Mul, Op::Div,  Op::Eq,
                                          Op::Ne,  Op::Lt,  Op::Le,  Op::Gt,   Op::Ge,
                                          Op::And, Op::Or,  Op::In,  Op::NotIn};
            n.op = kOps[static_cast<int>(e.binary)];
            n.kids.push_back(compile(*e.items[0], vars));
            n.kids.push_back(compile(*e.items[1], vars));
            checkMaterialNames(n);
            break;
        }
        default:
            fail(e.loc, "a rule holds if(), comparisons, and/or/not, in, numbers, strings and "
                        "a.property; not this");
        }
        return push(std::move(n));
    }

    std::uint32_t push(Node n) {
        nodes.push_back(std::move(n));
        return std::uint32_t(nodes.size() - 1);
    }
    std::uint32_t intern(const std::string& s) {
        for (std::size_t k = 0; k < strings.size(); ++k)
            if (strings[k] == s)
                return std::uint32_t(k);
        strings.push_back(s);
        return std::uint32_t(strings.size() - 1);
    }
    [[noreturn]] static void fail(const SourceLocation& at, const std::string& m) {
        throw ValueError(at.str() + ": " + m);
    }

    // `b == "water"`, `a in ["klei", "veen"]`: the names must be materials of that operand,
    // else the comparison could never hold and is almost surely a typo.
    void checkMaterialNames(const Node& n) {
        if (n.op != Op::Eq && n.op != Op::Ne && n.op != Op::In && n.op != Op::NotIn)
            return;
        const Node& l = nodes[n.kids[0]];
        const Node& r = nodes[n.kids[1]];
        auto check = [&](const Node& operand, const Node& str) {
            if (operand.op != Op::Operand || str.op != Op::String)
                return;
            try {
                algebra::resolveMaterial(*operands[operand.operand].materials, strings[str.str]);
            } catch (const Error& e) {
                fail(str.loc,
                     std::string("operand ") + ruleOperandName(operand.operand) + ": " + e.what());
            }
        };
        check(l, r);
        check(r, l);
        if ((n.op == Op::In || n.op == Op::NotIn) && r.op == Op::List)
            for (auto k : r.kids)
                check(l, nodes[k]);
    }

    void markResults(std::uint32_t k, MaterialTable& resultTable) {
        const Node& n = nodes[k];
        if (n.op == Op::If) {
            markResults(n.kids[1], resultTable);
            markResults(n.kids[2], resultTable);
        } else if (n.op == Op::String && !stringResult[n.str]) {
            stringResult[n.str] = algebra::findOrAddMaterial(resultTable, strings[n.str]);
        }
    }

    RV eval(std::uint32_t k, std::span<const MaterialId> ids,
            std::span<const std::span<const float>> props) const {
        const Node& n = nodes[k];
        auto kid = [&](std::size_t i) { return eval(n.kids[i], ids, props); };
        auto num = [](double v) {
            RV r;
            r.kind = RV::Num;
            r.num = v;
            return r;
        };
        auto boolean = [](bool v) {
            RV r;
            r.kind = RV::Bool;
            r.b = v;
            return r;
        };
        switch (n.op) {
        case Op::Number:
            return num(n.number);
        case Op::String: {
            RV r;
            r.kind = RV::Str;
            r.index = n.str;
            return r;
        }
        case Op::Bool:
            return boolean(n.boolean);
        case Op::Operand: {
            RV r;
            r.kind = RV::Mat;
            r.index = n.operand;
            r.id = ids[n.operand];
            return r;
        }
        case Op::Property: // no value where the operand has no interval: NaN compares false
            return num(n.operand < props.size() && n.column < props[n.operand].size()
                           ? double(props[n.operand][n.column])
                           : std::numeric_limits<double>::quiet_NaN());
        case Op::Not:
            return boolean(!truth(kid(0), n));
        case Op::Negate:
            return num(-number(kid(0), n));
        case Op::And:
            return boolean(truth(kid(0), n) && truth(kid(1), n));
        case Op::Or:
            return boolean(truth(kid(0), n) || truth(kid(1), n));
        case Op::Add:
            return num(number(kid(0), n) + number(kid(1), n));
        case Op::Sub:
            return num(number(kid(0), n) - number(kid(1), n));
        case Op::Mul:
            return num(number(kid(0), n) * number(kid(1), n));
        case Op::Div:
            return num(number(kid(0), n) / number(kid(1), n));
        case Op::Lt:
            return boolean(number(kid(0), n) < number(kid(1), n));
        case Op::Le:
            return boolean(number(kid(0), n) <= number(kid(1), n));
        case Op::Gt:
            return boolean(number(kid(0), n) > number(kid(1), n));
        case Op::Ge:
            return boolean(number(kid(0), n) >= number(kid(1), n));
        case Op::Eq:
            return boolean(equal(kid(0), kid(1)));
        case Op::Ne:
            return boolean(!equal(kid(0), kid(1)));
        case Op::In:
        case Op::NotIn: {
            RV l = kid(0);
            const Node& list = nodes[n.kids[1]];
            bool found = false;
            for (auto item : list.kids)
                found = found || equal(l, eval(item, ids, props));
            return boolean(n.op == Op::In ? found : !found);
        }
        case Op::If:
            return truth(kid(0), n) ? kid(1) : kid(2);
        case Op::List:
            fail(n.loc, "a list is only allowed on the right of 'in'");
        }
        return {};
    }

    static bool truth(const RV& v, const Node& n) {
        if (v.kind != RV::Bool)
            fail(n.loc, "expected a condition (true or false) here");
        return v.b;
    }
    static double number(const RV& v, const Node& n) {
        if (v.kind != RV::Num)
            fail(n.loc, "expected a number here");
        return v.num;
    }
    bool equal(const RV& x, const RV& y) const {
        if (x.kind == RV::Mat && y.kind == RV::Mat)
            return remap[x.index][x.id] == remap[y.index][y.id];
        if (x.kind == RV::Mat && y.kind == RV::Str)
            return stringIds[y.index][x.index] == x.id;
        if (x.kind == RV::Str && y.kind == RV::Mat)
            return equal(y, x);
        if (x.kind != y.kind)
            return false;
        switch (x.kind) {
        case RV::Num:
            return x.num == y.num;
        case RV::Str:
            return x.index == y.index;
        case RV::Bool:
            return x.b == y.b;
        default:
            return false;
        }
    }

    MaterialId result(std::span<const MaterialId> ids,
                      std::span<const std::span<const float>> props) const {
        RV v = eval(std::uint32_t(nodes.size() - 1), ids, props);
        if (v.kind == RV::Mat)
            return remap[v.index][v.id];
        if (v.kind == RV::Str && stringResult[v.index])
            return *stringResult[v.index];
        fail(loc, "the rule yields a number or a condition for some piece; expected a "
                  "material (a, b, ...) or a material name");
    }
};

CompiledRule::CompiledRule(const Expr& rule, std::vector<RuleOperand> operands,
                           MergedMaterials& merged, const std::map<std::string, Value>& variables)
    : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    m.operands = std::move(operands);
    m.remap = merged.remap;
    m.loc = rule.loc;
    m.compile(rule, variables);
    m.stringIds.resize(m.strings.size());
    for (std::size_t s = 0; s < m.strings.size(); ++s)
        for (const auto& op : m.operands) {
            std::optional<MaterialId> id;
            try {
                id = algebra::resolveMaterial(*op.materials, m.strings[s]);
            } catch (const ValueError&) { // not a material of this operand: never equal
            }
            m.stringIds[s].push_back(id);
        }
    m.stringResult.resize(m.strings.size());
    m.markResults(std::uint32_t(m.nodes.size() - 1), merged.table);
    // Tabulate every material combination when that is small and exact (no properties).
    std::size_t combos = 1;
    for (const auto& op : m.operands) {
        combos *= op.materials->size();
        if (combos > (std::size_t(1) << 20))
            break;
    }
    if (m.usesProperties || combos > (std::size_t(1) << 20))
        return;
    m.strides.resize(m.operands.size());
    std::size_t stride = 1;
    for (std::size_t k = 0; k < m.operands.size(); ++k) {
        m.strides[k] = stride;
        stride *= m.operands[k].materials->size();
    }
    std::vector<MaterialId> ids(m.operands.size(), 0);
    m.table.resize(combos);
    for (std::size_t c = 0; c < combos; ++c) {
        for (std::size_t k = 0; k < ids.size(); ++k)
            ids[k] = MaterialId((c / m.strides[k]) % m.operands[k].materials->size());
        m.table[c] = m.result(ids, {});
    }
}

CompiledRule::~CompiledRule() = default;
CompiledRule::CompiledRule(CompiledRule&&) noexcept = default;
CompiledRule& CompiledRule::operator=(CompiledRule&&) noexcept = default;

MaterialId CompiledRule::evaluate(std::span<const MaterialId> ids,
                                  std::span<const std::span<const float>> properties) const {
    const auto& m = *m_impl;
    if (!m.table.empty()) {
        std::size_t c = 0;
        for (std::size_t k = 0; k < ids.size(); ++k)
            c += ids[k] * m.strides[k];
        return m.table[c];
    }
    return m.result(ids, properties);
}

bool CompiledRule::usesProperties() const { return m_impl->usesProperties; }
bool CompiledRule::isTabulated() const { return !m_impl->table.empty(); }

} // namespace strata::script
