#pragma once
/// @file Functions.hpp
/// @brief The function registry: every script function declared once, with its parameters
/// (name, types, default), result type, a one-line description and an example. The checker,
/// the interpreter, `strata calc --help` and docs/calc.md all read it.

#include "strata/script/Ast.hpp"
#include "strata/script/Value.hpp"
#include "strata/util/Progress.hpp"

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace strata::script {

/// Runs `read`, which decodes the input file `path` (load's format detection and reading). The
/// CLI passes one that installs its crash guard around third-party decoders: the library
/// itself never takes over a program's signals.
using ReadScope =
    std::function<void(const std::filesystem::path& path, const std::function<void()>& read)>;

/// What a running script gives the functions it calls.
struct RunContext {
    std::ostream* out = nullptr;                             ///< where print() writes (may be null)
    ProgressFn progress;                                     ///< progress of long operators
    unsigned threads = 0;                                    ///< threads, 0 = all cores
    const std::map<std::string, Value>* variables = nullptr; ///< script variables (for rules)
    ReadScope readScope; ///< around every input file read (empty: the read runs as is)
};

/// One declared parameter.
struct ParamSpec {
    std::string name;         ///< as named arguments spell it
    TypeSet types = 0;        ///< accepted types
    bool required = true;     ///< must be given (else `defaultValue` is used)
    Value defaultValue;       ///< used when not given (nothing = absent)
    std::string defaultText;  ///< the default as documentation shows it
    bool variadic = false;    ///< takes every positional argument up to the parameters after it
    std::size_t minCount = 1; ///< variadic: fewest arguments
    std::string ruleOperands; ///< Rule: the parameter whose arguments are a, b, c ...
    TypeSet ruleResult = 0;   ///< Rule: what the expression must yield per piece
    std::string doc;          ///< one line: what it is, with its unit
};

/// A required parameter.
ParamSpec param(std::string name, TypeSet types, std::string doc);
/// An optional parameter with a default (`defaultText` as the docs show it).
ParamSpec option(std::string name, TypeSet types, Value defaultValue, std::string defaultText,
                 std::string doc);

/// A rule parameter: an expression over the per-piece materials a, b, ... of the arguments of
/// `operands`, yielding `result` (e.g. material or string: the piece's new material).
ParamSpec ruleParam(std::string name, std::string operands, TypeSet result, std::string doc);

/// The arguments of one call, bound to the parameters (defaults filled in).
class CallArgs {
  public:
    /// One bound parameter.
    struct Bound {
        Value value;                         ///< the argument or the default
        bool given = false;                  ///< the script gave it
        SourceLocation loc;                  ///< where the argument is (the call if not given)
        std::vector<Value> rest;             ///< variadic: every argument
        std::vector<SourceLocation> restLoc; ///< variadic: where each is
    };
    /// Arguments of a call at `callLoc` to `function`.
    CallArgs(std::string function, SourceLocation callLoc, std::vector<std::string> names,
             std::vector<Bound> bound, const RunContext& context);

    /// The value of a parameter (its default if not given).
    const Value& operator[](std::string_view name) const { return find(name).value; }
    /// The arguments of a variadic parameter.
    const std::vector<Value>& rest(std::string_view name) const { return find(name).rest; }
    /// Where the variadic arguments are.
    const std::vector<SourceLocation>& restLoc(std::string_view name) const {
        return find(name).restLoc;
    }
    /// True if the script gave the parameter.
    bool given(std::string_view name) const { return find(name).given; }
    /// Where the argument is, or the call when it was not given.
    const SourceLocation& loc(std::string_view name) const { return find(name).loc; }
    /// Where the call is.
    const SourceLocation& callLoc() const { return m_callLoc; }
    /// The called function's name.
    const std::string& function() const { return m_function; }
    /// The running script's context.
    const RunContext& context() const { return m_context; }
    /// Throw ValueError "loc: function: message" for the argument `name`.
    [[noreturn]] void fail(std::string_view name, const std::string& message) const;

  private:
    const Bound& find(std::string_view name) const;
    std::string m_function;
    SourceLocation m_callLoc;
    std::vector<std::string> m_names;
    std::vector<Bound> m_bound;
    const RunContext& m_context;
};

/// A function's implementation.
using FunctionImpl = std::function<Value(const CallArgs&)>;

/// One declared function.
struct FunctionSpec {
    std::string name;              ///< as scripts call it
    std::string group;             ///< documentation group, e.g. "local"
    std::vector<ParamSpec> params; ///< in positional order
    TypeSet result = 0;            ///< what it returns
    std::string summary;           ///< one line, what it computes
    std::string example;           ///< one script line using it
    FunctionImpl impl;             ///< what it does
};

/// The table of functions, in registration order.
class FunctionRegistry {
  public:
    /// Add a function (throws ValueError for a repeated name).
    void add(FunctionSpec spec);
    /// The function of that name, or null.
    const FunctionSpec* find(std::string_view name) const;
    /// Every name, sorted.
    std::vector<std::string> names() const;
    /// Every function, in registration order.
    const std::vector<FunctionSpec>& functions() const { return m_functions; }

  private:
    std::vector<FunctionSpec> m_functions;
};

/// Every function Strata scripts can call (library strata::script_io, which adds load and save
/// to operatorFunctions()).
const FunctionRegistry& standardFunctions();

/// Every function but load and save (library strata::script, which needs no file formats).
const FunctionRegistry& operatorFunctions();

/// `name(p: type, q: type = default) -> type`.
std::string signature(const FunctionSpec& spec);

/// The function list of `strata calc --help`: per group, each signature, summary and example.
std::string functionHelp(const FunctionRegistry& registry);

/// The function reference of docs/calc.md in Markdown: per group, each function's signature,
/// summary, parameters (type, default, meaning) and example.
std::string functionReference(const FunctionRegistry& registry);

/// Which argument expression goes to which parameter of a call (shared by checker and
/// interpreter). Throws ParseError at the call for an unknown function or named argument
/// (suggesting the nearest), too many or missing arguments.
struct ArgumentBinding {
    const FunctionSpec* spec = nullptr;          ///< the called function
    std::vector<std::vector<const Expr*>> exprs; ///< per parameter: its argument(s), or none
};

/// Bind the arguments of `call` (a Call node) to the parameters of the function it names.
ArgumentBinding bindArguments(const Expr& call, const FunctionRegistry& registry);

} // namespace strata::script
