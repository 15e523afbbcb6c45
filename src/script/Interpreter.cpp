// The tree-walking interpreter of checked scripts.

#include "strata/script/Interpreter.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <charconv>
#include <cmath>

#include <omp.h>

namespace strata::script {

Value parseSetValue(std::string_view text) {
    double v = 0.0;
    auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (!text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size())
        return Value::number(v);
    return Value::string(std::string(text));
}

std::map<std::string, TypeSet> typesOf(const std::map<std::string, Value>& values) {
    std::map<std::string, TypeSet> out;
    for (const auto& [name, v] : values)
        out[name] = bit(v.type());
    return out;
}

namespace {

[[noreturn]] void fail(const SourceLocation& at, const std::string& message) {
    throw ValueError(at.str() + ": " + message);
}

// The same error type with more context in front.
[[noreturn]] void rethrowWith(const Error& e, const std::string& prefix) {
    std::string m = prefix + e.what();
    if (dynamic_cast<const ParseError*>(&e))
        throw ParseError(m);
    if (dynamic_cast<const IoError*>(&e))
        throw IoError(m);
    if (dynamic_cast<const UnsupportedError*>(&e))
        throw UnsupportedError(m);
    if (dynamic_cast<const ValueError*>(&e))
        throw ValueError(m);
    throw Error(m);
}

bool valuesEqual(const Value& a, const Value& b) {
    if (a.type() != b.type())
        return false;
    switch (a.type()) {
    case Type::Number:
        return a.asNumber() == b.asNumber();
    case Type::String:
        return a.asString() == b.asString();
    case Type::Bool:
        return a.asBool() == b.asBool();
    case Type::Point:
        return a.asPoint() == b.asPoint();
    case Type::Nothing:
        return true;
    default:
        return a.data == b.data; // same shared object
    }
}

std::string asText(const Value& v) {
    return v.type() == Type::String ? v.asString() : shortestDecimal(v.asNumber());
}

class Interpreter {
  public:
    Interpreter(const Program& program, const FunctionRegistry& registry,
                std::map<std::string, Value> vars, const RunOptions& options)
        : m_program(program), m_registry(registry), m_vars(std::move(vars)) {
        m_context.out = options.out;
        m_context.progress = options.progress;
        m_context.threads = options.threads;
        m_context.readScope = options.readScope;
        m_context.variables = &m_vars;
    }

    std::map<std::string, Value> run() {
        const auto& statements = m_program.statements;
        for (std::size_t k = 0; k < statements.size(); ++k) {
            const auto& s = statements[k];
            // Per statement, so a long script shows where it is even between operators.
            reportProgress(m_context.progress,
                           "calc line " + std::to_string(s.value->loc.line) +
                               (s.value->kind == ExprKind::Call ? " " + s.value->text + "()" : ""),
                           double(k) / double(statements.size()));
            Value v = eval(*s.value);
            if (!s.target.empty())
                m_vars[s.target] = std::move(v);
        }
        return std::move(m_vars);
    }

  private:
    Value eval(const Expr& e) {
        switch (e.kind) {
        case ExprKind::Number:
            return Value::number(e.number);
        case ExprKind::String:
            return Value::string(e.text);
        case ExprKind::Bool:
            return Value::boolean(e.boolean);
        case ExprKind::Name: {
            auto it = m_vars.find(e.text);
            if (it == m_vars.end())
                fail(e.loc, "unknown variable '" + e.text + "'");
            return it->second;
        }
        case ExprKind::Tuple: {
            std::vector<double> c;
            for (const auto& item : e.items)
                c.push_back(number(*item, "a point's coordinate"));
            return Value::point(std::move(c));
        }
        case ExprKind::List: {
            ValueList l;
            for (const auto& item : e.items)
                l.push_back(eval(*item));
            return Value::list(std::move(l));
        }
        case ExprKind::Dict: {
            ValueDict d;
            for (std::size_t k = 0; k + 1 < e.items.size(); k += 2) {
                Value key = eval(*e.items[k]);
                if (key.type() != Type::String)
                    fail(e.items[k]->loc, "a dictionary key must be a string");
                d.emplace_back(key.asString(), eval(*e.items[k + 1]));
            }
            return Value::dict(std::move(d));
        }
        case ExprKind::Call:
            return call(e);
        case ExprKind::If:
            return eval(*e.items[boolean(*e.items[0], "the condition of if()") ? 1 : 2]);
        case ExprKind::Member:
            fail(e.loc, "'." + e.text + "' reads a property of a per-piece material inside a rule");
        case ExprKind::Unary:
            if (e.unary == UnaryOp::Negate)
                return Value::number(-number(*e.items[0], "'-'"));
            return Value::boolean(!boolean(*e.items[0], "'not'"));
        case ExprKind::Binary:
            return binary(e);
        }
        return {};
    }

    double number(const Expr& e, const std::string& what) {
        Value v = eval(e);
        if (v.type() != Type::Number)
            fail(e.loc, what + " must be a number, not " + typeName(v.type()));
        return v.asNumber();
    }
    bool boolean(const Expr& e, const std::string& what) {
        Value v = eval(e);
        if (v.type() != Type::Bool)
            fail(e.loc, what + " must be a bool, not " + typeName(v.type()));
        return v.asBool();
    }

    Value binary(const Expr& e) {
        std::string op = std::string("'") + operatorText(e.binary) + "'";
        if (e.binary == BinaryOp::And || e.binary == BinaryOp::Or) {
            bool l = boolean(*e.items[0], "the left of " + op);
            if (e.binary == BinaryOp::And ? !l : l)
                return Value::boolean(l); // short circuit
            return Value::boolean(boolean(*e.items[1], "the right of " + op));
        }
        Value l = eval(*e.items[0]);
        Value r = eval(*e.items[1]);
        auto num = [&](const Value& v, const char* side) {
            if (v.type() != Type::Number)
                fail(e.loc, std::string("the ") + side + " of " + op + " must be a number, not " +
                                typeName(v.type()));
            return v.asNumber();
        };
        switch (e.binary) {
        case BinaryOp::Add:
            if (l.type() == Type::String || r.type() == Type::String) {
                if ((l.type() != Type::String && l.type() != Type::Number) ||
                    (r.type() != Type::String && r.type() != Type::Number))
                    fail(e.loc, "'+' joins strings and numbers, not " +
                                    std::string(typeName(l.type())) + " and " + typeName(r.type()));
                return Value::string(asText(l) + asText(r));
            }
            return Value::number(num(l, "left") + num(r, "right"));
        case BinaryOp::Sub:
            return Value::number(num(l, "left") - num(r, "right"));
        case BinaryOp::Mul:
            return Value::number(num(l, "left") * num(r, "right"));
        case BinaryOp::Div:
            return Value::number(num(l, "left") / num(r, "right"));
        case BinaryOp::Lt:
            return Value::boolean(num(l, "left") < num(r, "right"));
        case BinaryOp::Le:
            return Value::boolean(num(l, "left") <= num(r, "right"));
        case BinaryOp::Gt:
            return Value::boolean(num(l, "left") > num(r, "right"));
        case BinaryOp::Ge:
            return Value::boolean(num(l, "left") >= num(r, "right"));
        case BinaryOp::Eq:
            return Value::boolean(valuesEqual(l, r));
        case BinaryOp::Ne:
            return Value::boolean(!valuesEqual(l, r));
        case BinaryOp::In:
        case BinaryOp::NotIn: {
            if (r.type() != Type::List)
                fail(e.items[1]->loc, "the right of " + op + " must be a list");
            bool found = false;
            for (const auto& item : r.asList())
                found = found || valuesEqual(l, item);
            return Value::boolean(e.binary == BinaryOp::In ? found : !found);
        }
        default:
            return {};
        }
    }

    CallArgs::Bound bindOne(const ParamSpec& p, const std::vector<const Expr*>& exprs,
                            const Expr& call) {
        CallArgs::Bound b;
        b.given = !exprs.empty();
        b.loc = exprs.empty() ? call.loc : exprs.front()->loc;
        if (p.types & bit(Type::Rule)) {
            b.value = exprs.empty() ? p.defaultValue : Value::rule(exprs.front());
            return b;
        }
        for (const Expr* x : exprs) {
            Value v = eval(*x);
            if (!(bit(v.type()) & p.types))
                fail(x->loc, "the argument '" + p.name + "' of " + call.text + "() must be " +
                                 typeSetName(p.types) + ", not " + typeName(v.type()));
            b.rest.push_back(std::move(v));
            b.restLoc.push_back(x->loc);
        }
        if (p.variadic)
            b.value = Value::list(b.rest);
        else
            b.value = b.given ? b.rest.front() : p.defaultValue;
        return b;
    }

    Value call(const Expr& e) {
        auto binding = bindArguments(e, m_registry);
        const auto& spec = *binding.spec;
        std::vector<std::string> names;
        std::vector<CallArgs::Bound> bound;
        for (std::size_t k = 0; k < spec.params.size(); ++k) {
            names.push_back(spec.params[k].name);
            bound.push_back(bindOne(spec.params[k], binding.exprs[k], e));
        }
        CallArgs args(spec.name, e.loc, std::move(names), std::move(bound), m_context);
        try {
            return spec.impl(args);
        } catch (const Error& err) {
            std::string what = err.what();
            if (what.rfind(m_program.fileName + ":", 0) == 0)
                throw;
            rethrowWith(err, e.loc.str() + ": " + spec.name + ": ");
        }
    }

    const Program& m_program;
    const FunctionRegistry& m_registry;
    std::map<std::string, Value> m_vars;
    RunContext m_context;
};

} // namespace

std::map<std::string, Value> runProgram(const Program& program, const FunctionRegistry& registry,
                                        std::map<std::string, Value> predefined,
                                        const RunOptions& options) {
    // Operators without a threads option use OpenMP's default team: --threads bounds it too.
    if (options.threads > 0)
        omp_set_num_threads(int(options.threads));
    return Interpreter(program, registry, std::move(predefined), options).run();
}

} // namespace strata::script
