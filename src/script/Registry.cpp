// The function registry, call arguments, and binding a call's arguments to parameters.

#include "strata/script/Functions.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>

namespace strata::script {

ParamSpec param(std::string name, TypeSet types, std::string doc) {
    ParamSpec p;
    p.name = std::move(name);
    p.types = types;
    p.doc = std::move(doc);
    return p;
}

ParamSpec option(std::string name, TypeSet types, Value defaultValue, std::string defaultText,
                 std::string doc) {
    ParamSpec p = param(std::move(name), types, std::move(doc));
    p.required = false;
    p.defaultValue = std::move(defaultValue);
    p.defaultText = std::move(defaultText);
    return p;
}

ParamSpec ruleParam(std::string name, std::string operands, TypeSet result, std::string doc) {
    ParamSpec p = param(std::move(name), bit(Type::Rule), std::move(doc));
    p.ruleOperands = std::move(operands);
    p.ruleResult = result;
    return p;
}

CallArgs::CallArgs(std::string function, SourceLocation callLoc, std::vector<std::string> names,
                   std::vector<Bound> bound, const RunContext& context)
    : m_function(std::move(function)), m_callLoc(std::move(callLoc)), m_names(std::move(names)),
      m_bound(std::move(bound)), m_context(context) {}

const CallArgs::Bound& CallArgs::find(std::string_view name) const {
    for (std::size_t k = 0; k < m_names.size(); ++k)
        if (m_names[k] == name)
            return m_bound[k];
    // A binding asked for a parameter it did not declare: a programming error.
    throw std::logic_error(m_function + "() has no parameter " + std::string(name));
}

void CallArgs::fail(std::string_view name, const std::string& message) const {
    throw ValueError(loc(name).str() + ": " + m_function + ": " + message);
}

void FunctionRegistry::add(FunctionSpec spec) {
    if (find(spec.name))
        throw ValueError("the script function " + spec.name + " is declared twice");
    m_functions.push_back(std::move(spec));
}

const FunctionSpec* FunctionRegistry::find(std::string_view name) const {
    for (const auto& f : m_functions)
        if (f.name == name)
            return &f;
    return nullptr;
}

std::vector<std::string> FunctionRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& f : m_functions)
        out.push_back(f.name);
    std::sort(out.begin(), out.end());
    return out;
}

std::string signature(const FunctionSpec& spec) {
    std::string s = spec.name + "(";
    for (std::size_t k = 0; k < spec.params.size(); ++k) {
        const auto& p = spec.params[k];
        if (k)
            s += ", ";
        s += p.name + ": " + typeSetName(p.types);
        if (p.variadic)
            s += "...";
        if (!p.required)
            s += " = " + p.defaultText;
    }
    return s + ") -> " + typeSetName(spec.result);
}

std::string functionHelp(const FunctionRegistry& registry) {
    std::vector<std::string> groups;
    for (const auto& f : registry.functions())
        if (std::find(groups.begin(), groups.end(), f.group) == groups.end())
            groups.push_back(f.group);
    std::string s;
    for (const auto& g : groups) {
        s += g + ":\n";
        for (const auto& f : registry.functions()) {
            if (f.group != g)
                continue;
            s += "  " + signature(f) + "\n      " + f.summary + "\n      e.g. " + f.example + "\n";
        }
    }
    return s;
}

std::string functionReference(const FunctionRegistry& registry) {
    std::vector<std::string> groups;
    for (const auto& f : registry.functions())
        if (std::find(groups.begin(), groups.end(), f.group) == groups.end())
            groups.push_back(f.group);
    std::string s;
    for (const auto& g : groups) {
        s += "### " + g + "\n\n";
        for (const auto& f : registry.functions()) {
            if (f.group != g)
                continue;
            s += "#### " + f.name + "\n\n`" + signature(f) + "`\n\n" + f.summary + "\n\n";
            for (const auto& p : f.params) {
                s += "- `" + p.name + "` (" + typeSetName(p.types) +
                     (p.variadic ? ", one or more" : "");
                if (!p.required)
                    s += ", default " + p.defaultText;
                s += "): " + p.doc + "\n";
            }
            s += "\nExample: `" + f.example + "`\n\n";
        }
    }
    return s;
}

namespace {
[[noreturn]] void bindError(const SourceLocation& at, const std::string& message) {
    throw ParseError(at.str() + ": " + message);
}

std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
    auto m = closestMatch(word, candidates);
    return m ? " (did you mean '" + *m + "'?)" : "";
}

// How many positional arguments the variadic parameter at `v` takes.
std::size_t variadicCount(const FunctionSpec& spec, std::size_t v, std::size_t positional) {
    std::size_t afterRequired = 0;
    for (std::size_t k = v + 1; k < spec.params.size(); ++k)
        afterRequired += spec.params[k].required;
    return positional > v + afterRequired ? positional - v - afterRequired : 0;
}
} // namespace

ArgumentBinding bindArguments(const Expr& call, const FunctionRegistry& registry) {
    ArgumentBinding b;
    b.spec = registry.find(call.text);
    if (!b.spec) {
        if (call.text == "if")
            bindError(call.loc, "if takes a condition, a then-value and an else-value");
        bindError(call.loc, "unknown function '" + call.text + "'" +
                                suggestion(call.text, registry.names()) +
                                "; expected one of the functions listed by strata calc --help");
    }
    const auto& spec = *b.spec;
    b.exprs.resize(spec.params.size());
    std::size_t positional = 0;
    while (positional < call.args.size() && call.args[positional].name.empty())
        ++positional;
    // Positional arguments fill the parameters in order; a variadic one takes its share.
    std::size_t arg = 0;
    for (std::size_t k = 0; k < spec.params.size() && arg < positional; ++k) {
        std::size_t take = spec.params[k].variadic ? variadicCount(spec, k, positional) : 1;
        for (std::size_t n = 0; n < take && arg < positional; ++n)
            b.exprs[k].push_back(call.args[arg++].value.get());
    }
    if (arg < positional)
        bindError(call.args[arg].value->loc,
                  call.text + "() takes at most " + std::to_string(arg) +
                      " positional arguments, this is one more; expected " + signature(spec));
    std::vector<std::string> names;
    for (const auto& p : spec.params)
        names.push_back(p.name);
    for (std::size_t a = positional; a < call.args.size(); ++a) {
        const auto& named = call.args[a];
        auto it = std::find(names.begin(), names.end(), named.name);
        if (it == names.end())
            bindError(named.nameLoc, call.text + "() has no argument '" + named.name + "'" +
                                         suggestion(named.name, names) + "; expected " +
                                         signature(spec));
        auto k = std::size_t(it - names.begin());
        if (!b.exprs[k].empty())
            bindError(named.nameLoc, "the argument '" + named.name + "' of " + call.text +
                                         "() is already given by position; expected it once");
        b.exprs[k].push_back(named.value.get());
    }
    for (std::size_t k = 0; k < spec.params.size(); ++k) {
        const auto& p = spec.params[k];
        if (p.variadic && b.exprs[k].size() < p.minCount && p.required)
            bindError(call.loc, call.text + "() needs at least " + std::to_string(p.minCount) +
                                    " values for '" + p.name + "'; expected " + signature(spec));
        if (p.required && b.exprs[k].empty())
            bindError(call.loc, call.text + "() is missing the argument '" + p.name + "' (" +
                                    p.doc + "); expected " + signature(spec));
    }
    return b;
}

} // namespace strata::script
