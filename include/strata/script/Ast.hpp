#pragma once
/// @file Ast.hpp
/// @brief The syntax tree of a map-algebra script: expressions and statements, each with the
/// place in the script it came from.

#include "strata/util/SourceLocation.hpp"

#include <memory>
#include <string>
#include <vector>

namespace strata::script {

/// What an expression node is.
enum class ExprKind {
    Number, ///< a number literal (`number`)
    String, ///< a string literal (`text`)
    Bool,   ///< true or false (`boolean`)
    Name,   ///< a variable, or a per-piece material a, b, c in a rule (`text`)
    Tuple,  ///< (x, y) or (x, y, z): a point (`items`)
    List,   ///< [e, ...] (`items`)
    Dict,   ///< {"key": value, ...} (`items`: key, value, key, value ...)
    Call,   ///< f(positional..., name = value...) (`text` = function name, `args`)
    If,     ///< if(condition, then, else) (`items`: the three)
    Member, ///< a.density: a property of a per-piece material (`items[0]`, `text` = property)
    Unary,  ///< -x, not x (`unary`, `items[0]`)
    Binary, ///< x op y (`binary`, `items[0]`, `items[1]`)
};

/// Prefix operators.
enum class UnaryOp { Negate, Not };

/// Infix operators; In is `x in [..]`, NotIn is `x not in [..]`.
enum class BinaryOp { Add, Sub, Mul, Div, Eq, Ne, Lt, Le, Gt, Ge, And, Or, In, NotIn };

struct Expr;
/// An owned expression node.
using ExprPtr = std::unique_ptr<Expr>;

/// One argument of a call: positional when `name` is empty.
struct Argument {
    std::string name;       ///< parameter name for `name = value`, empty for positional
    SourceLocation nameLoc; ///< where the name is (for unknown-name messages)
    ExprPtr value;          ///< the argument expression
};

/// An expression node; which fields are used depends on `kind`.
struct Expr {
    ExprKind kind = ExprKind::Number; ///< what the node is
    SourceLocation loc;               ///< where it starts in the script
    double number = 0.0;              ///< Number: the value
    bool boolean = false;             ///< Bool: the value
    std::string text;                 ///< String: value; Name/Call: name; Member: property
    UnaryOp unary = UnaryOp::Negate;  ///< Unary: the operator
    BinaryOp binary = BinaryOp::Add;  ///< Binary: the operator
    std::vector<ExprPtr> items;       ///< operands and elements, see ExprKind
    std::vector<Argument> args;       ///< Call: arguments in script order
};

/// `target = value`, or a bare expression (a call such as save(...)) when target is empty.
struct Statement {
    std::string target;       ///< assigned variable, empty for an expression statement
    SourceLocation targetLoc; ///< where the target name is
    ExprPtr value;            ///< the right-hand side
};

/// A parsed script.
struct Program {
    std::string fileName;              ///< as given by the user, "<expr>" for --expr text
    std::vector<Statement> statements; ///< in script order
};

/// The operator as written in a script, e.g. "==" or "not in".
const char* operatorText(BinaryOp op);

} // namespace strata::script
