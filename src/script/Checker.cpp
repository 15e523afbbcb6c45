// The static checker: infers the type (set) of every expression and variable.

#include "strata/script/Checker.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>

namespace strata::script {

std::string ruleOperandName(std::size_t index) {
    return std::string(1, char('a' + std::min<std::size_t>(index, 25)));
}

namespace {

constexpr TypeSet kNumber = bit(Type::Number);
constexpr TypeSet kString = bit(Type::String);
constexpr TypeSet kBool = bit(Type::Bool);
constexpr TypeSet kMaterial = bit(Type::Material);

[[noreturn]] void fail(const SourceLocation& at, const std::string& message) {
    throw ParseError(at.str() + ": " + message);
}

class Checker {
  public:
    Checker(const FunctionRegistry& registry, std::map<std::string, TypeSet> variables)
        : m_registry(registry), m_vars(std::move(variables)) {}

    std::map<std::string, TypeSet> run(const Program& program) {
        for (const auto& s : program.statements) {
            TypeSet t = check(*s.value);
            if (!s.target.empty()) {
                if (t == bit(Type::Nothing))
                    fail(s.targetLoc, "'" + s.target +
                                          "' would be nothing: " + describeCall(*s.value) +
                                          " returns no value; "
                                          "expected a call that computes something");
                m_vars[s.target] = t;
            }
        }
        return m_vars;
    }

  private:
    static std::string describeCall(const Expr& e) {
        return e.kind == ExprKind::Call ? e.text + "()" : "the expression";
    }

    TypeSet check(const Expr& e) {
        switch (e.kind) {
        case ExprKind::Number:
            return kNumber;
        case ExprKind::String:
            return kString;
        case ExprKind::Bool:
            return kBool;
        case ExprKind::Name:
            return name(e);
        case ExprKind::Tuple:
            return tuple(e);
        case ExprKind::List:
            for (const auto& item : e.items)
                value(*item, "a list element");
            return bit(Type::List);
        case ExprKind::Dict:
            for (std::size_t k = 0; k + 1 < e.items.size(); k += 2) {
                if (!(value(*e.items[k], "a dictionary key") & kString))
                    fail(e.items[k]->loc, "a dictionary key must be a string, as in "
                                          "{\"klei\": \"clay\"}");
                value(*e.items[k + 1], "a dictionary value");
            }
            return bit(Type::Dict);
        case ExprKind::Call:
            return call(e);
        case ExprKind::If: {
            expect(*e.items[0], kBool, "the condition of if()");
            return check(*e.items[1]) | check(*e.items[2]);
        }
        case ExprKind::Member: {
            if (m_ruleOperands == 0)
                fail(e.loc, "'." + e.text +
                                "' reads a property of a per-piece material; "
                                "expected it inside a rule, as in overlay(m, w, if(a.density > "
                                "1800, a, b))");
            expect(*e.items[0], kMaterial, "the left of '." + e.text + "'");
            return kNumber;
        }
        case ExprKind::Unary:
            if (e.unary == UnaryOp::Negate)
                return expect(*e.items[0], kNumber, "'-'"), kNumber;
            return expect(*e.items[0], kBool, "'not'"), kBool;
        case ExprKind::Binary:
            return binary(e);
        }
        return 0;
    }

    // The type of an expression that must be a value (not nothing).
    TypeSet value(const Expr& e, const std::string& what) {
        TypeSet t = check(e);
        if (t == bit(Type::Nothing))
            fail(e.loc, what + " is nothing (" + describeCall(e) +
                            " returns no value); "
                            "expected a value");
        return t;
    }

    TypeSet expect(const Expr& e, TypeSet want, const std::string& what) {
        TypeSet t = check(e);
        if (!(t & want))
            fail(e.loc, what + " must be " + typeSetName(want) + ", not " + typeSetName(t));
        return t;
    }

    TypeSet name(const Expr& e) {
        for (std::size_t k = 0; k < m_ruleOperands; ++k)
            if (e.text == ruleOperandName(k))
                return kMaterial;
        auto it = m_vars.find(e.text);
        if (it != m_vars.end()) {
            if (m_ruleOperands && !(it->second & (kNumber | kString | kBool)))
                fail(e.loc, "a rule can use variables holding numbers, strings or bools; '" +
                                e.text + "' holds " + typeSetName(it->second));
            return it->second;
        }
        if (m_registry.find(e.text))
            fail(e.loc, "'" + e.text + "' is a function; expected a call, " + e.text + "(...)");
        std::vector<std::string> candidates;
        for (std::size_t k = 0; k < m_ruleOperands; ++k)
            candidates.push_back(ruleOperandName(k));
        for (const auto& [n, t] : m_vars)
            if (!m_ruleOperands || (t & (kNumber | kString | kBool)))
                candidates.push_back(n);
        auto near = closestMatch(e.text, candidates);
        std::string hint = near ? " (did you mean '" + *near + "'?)" : "";
        if (m_ruleOperands)
            fail(e.loc, "unknown name '" + e.text + "'" + hint +
                            "; expected a variable or a "
                            "per-piece material " +
                            operandList());
        fail(e.loc, "unknown variable '" + e.text + "'" + hint +
                        "; expected a variable assigned above, or one given with --set " + e.text +
                        "=VALUE");
    }

    std::string operandList() const {
        std::string s;
        for (std::size_t k = 0; k < m_ruleOperands; ++k)
            s += (k ? (k + 1 == m_ruleOperands ? " or " : ", ") : "") + ruleOperandName(k);
        return s;
    }

    TypeSet tuple(const Expr& e) {
        if (e.items.size() < 2 || e.items.size() > 3)
            fail(e.loc, "a point has 2 or 3 coordinates, this one " +
                            std::to_string(e.items.size()) + "; expected (x, y) or (x, y, z)");
        for (const auto& item : e.items)
            expect(*item, kNumber, "a point's coordinate");
        return bit(Type::Point);
    }

    TypeSet call(const Expr& e) {
        if (m_ruleOperands)
            fail(e.loc, "a rule is evaluated per piece and cannot call " + e.text +
                            "(); "
                            "expected if(), comparisons, and/or/not, in, and a.property");
        auto binding = bindArguments(e, m_registry);
        const auto& spec = *binding.spec;
        for (std::size_t k = 0; k < spec.params.size(); ++k) {
            const auto& p = spec.params[k];
            for (const Expr* arg : binding.exprs[k]) {
                if (p.types & bit(Type::Rule)) {
                    rule(*arg, spec, binding, p);
                    continue;
                }
                TypeSet t = check(*arg);
                if (!(t & p.types))
                    fail(arg->loc, "the argument '" + p.name + "' of " + spec.name + "() must be " +
                                       typeSetName(p.types) + ", not " + typeSetName(t) + " (" +
                                       p.doc + ")");
            }
        }
        return spec.result;
    }

    void rule(const Expr& arg, const FunctionSpec& spec, const ArgumentBinding& binding,
              const ParamSpec& p) {
        std::size_t operands = 0;
        for (std::size_t k = 0; k < spec.params.size(); ++k)
            if (spec.params[k].name == p.ruleOperands)
                operands = binding.exprs[k].size();
        std::size_t saved = m_ruleOperands;
        m_ruleOperands = std::max<std::size_t>(operands, 1);
        TypeSet t = check(arg);
        m_ruleOperands = saved;
        if (!(t & p.ruleResult))
            fail(startOf(arg), "the rule of " + spec.name + "() yields " + typeSetName(t) +
                                   "; expected " + typeSetName(p.ruleResult) + " per piece (" +
                                   p.doc + ")");
    }

    // Where an expression's text begins (a binary node's own place is its operator).
    static const SourceLocation& startOf(const Expr& e) {
        if ((e.kind == ExprKind::Binary || e.kind == ExprKind::Member) && !e.items.empty())
            return startOf(*e.items[0]);
        return e.loc;
    }

    TypeSet binary(const Expr& e) {
        const Expr& l = *e.items[0];
        const Expr& r = *e.items[1];
        std::string op = std::string("'") + operatorText(e.binary) + "'";
        switch (e.binary) {
        case BinaryOp::Add: {
            TypeSet a = value(l, "the left of '+'"), b = value(r, "the right of '+'");
            TypeSet out = 0;
            if ((a & kNumber) && (b & kNumber))
                out |= kNumber;
            if (((a & kString) && (b & (kString | kNumber))) || ((b & kString) && (a & kNumber)))
                out |= kString;
            if (!out)
                fail(e.loc, "'+' adds numbers or joins strings, not " + typeSetName(a) + " and " +
                                typeSetName(b));
            return out;
        }
        case BinaryOp::Sub:
        case BinaryOp::Mul:
        case BinaryOp::Div:
        case BinaryOp::Lt:
        case BinaryOp::Le:
        case BinaryOp::Gt:
        case BinaryOp::Ge:
            expect(l, kNumber, "the left of " + op);
            expect(r, kNumber, "the right of " + op);
            return e.binary <= BinaryOp::Div ? kNumber : kBool;
        case BinaryOp::Eq:
        case BinaryOp::Ne: {
            TypeSet a = value(l, "the left of " + op), b = value(r, "the right of " + op);
            TypeSet textual = kString | kMaterial;
            bool ok = (a & b & (kNumber | kBool | kString | bit(Type::Point))) ||
                      ((a & textual) && (b & textual));
            if (!ok)
                fail(e.loc, op + " compares values of one kind, not " + typeSetName(a) + " and " +
                                typeSetName(b));
            return kBool;
        }
        case BinaryOp::And:
        case BinaryOp::Or:
            expect(l, kBool, "the left of " + op);
            expect(r, kBool, "the right of " + op);
            return kBool;
        case BinaryOp::In:
        case BinaryOp::NotIn:
            value(l, "the left of " + op);
            expect(r, bit(Type::List), "the right of " + op);
            return kBool;
        }
        return 0;
    }

    const FunctionRegistry& m_registry;
    std::map<std::string, TypeSet> m_vars;
    std::size_t m_ruleOperands = 0; // inside a rule: how many of a, b, c ... are bound
};

} // namespace

std::map<std::string, TypeSet> checkProgram(const Program& program,
                                            const FunctionRegistry& registry,
                                            const std::map<std::string, TypeSet>& predefined) {
    return Checker(registry, predefined).run(program);
}

} // namespace strata::script
