// Recursive-descent parser of the script language; grammar in docs/calc.md.

#include "strata/script/Parser.hpp"

#include "Lexer.hpp"

#include "strata/util/Error.hpp"

namespace strata::script {

using detail::Tok;
using detail::Token;

const char* operatorText(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add:
        return "+";
    case BinaryOp::Sub:
        return "-";
    case BinaryOp::Mul:
        return "*";
    case BinaryOp::Div:
        return "/";
    case BinaryOp::Eq:
        return "==";
    case BinaryOp::Ne:
        return "!=";
    case BinaryOp::Lt:
        return "<";
    case BinaryOp::Le:
        return "<=";
    case BinaryOp::Gt:
        return ">";
    case BinaryOp::Ge:
        return ">=";
    case BinaryOp::And:
        return "and";
    case BinaryOp::Or:
        return "or";
    case BinaryOp::In:
        return "in";
    case BinaryOp::NotIn:
        return "not in";
    }
    return "?";
}

namespace {

class Parser {
  public:
    Parser(std::vector<Token> tokens, const ParseLimits& limits)
        : m_tokens(std::move(tokens)), m_limits(limits) {}

    std::vector<Statement> program() {
        std::vector<Statement> out;
        while (peek().kind == Tok::End)
            next();
        while (peek().kind != Tok::Eof) {
            out.push_back(statement());
            if (peek().kind != Tok::End)
                fail(peek(), "an operator, or the end of the statement (a new line or ';')");
            while (peek().kind == Tok::End)
                next();
        }
        return out;
    }

  private:
    // Counts nesting on the way down so hostile input cannot overflow the stack.
    struct Depth {
        explicit Depth(Parser& p) : m_p(p) {
            if (++m_p.m_depth > m_p.m_limits.maxDepth)
                throw ParseError(m_p.peek().loc.str() + ": expressions nest deeper than " +
                                 std::to_string(m_p.m_limits.maxDepth) +
                                 " levels; expected a flatter script (assign parts to "
                                 "variables)");
        }
        ~Depth() { --m_p.m_depth; }
        Parser& m_p;
    };
    // Each operator of a left-associative chain (a + b + c) adds a level to the tree.
    struct Chain {
        explicit Chain(Parser& p) : m_p(p) {}
        void step() {
            Depth check(m_p); // throws past the limit
            ++m_p.m_depth, ++m_count;
        }
        ~Chain() { m_p.m_depth -= m_count; }
        Parser& m_p;
        std::size_t m_count = 0;
    };

    const Token& peek(std::size_t ahead = 0) const {
        std::size_t i = std::min(m_pos + ahead, m_tokens.size() - 1);
        return m_tokens[i];
    }
    const Token& next() {
        const Token& t = m_tokens[m_pos];
        if (m_pos + 1 < m_tokens.size())
            ++m_pos;
        return t;
    }
    bool isKeyword(const char* word, std::size_t ahead = 0) const {
        return peek(ahead).kind == Tok::Keyword && peek(ahead).text == word;
    }
    [[noreturn]] void fail(const Token& at, const std::string& expected) const {
        throw ParseError(at.loc.str() + ": found " + detail::describe(at) + "; expected " +
                         expected);
    }
    const Token& expect(Tok kind, const std::string& expected) {
        if (peek().kind != kind)
            fail(peek(), expected);
        return next();
    }
    static ExprPtr node(ExprKind kind, const SourceLocation& loc) {
        auto e = std::make_unique<Expr>();
        e->kind = kind;
        e->loc = loc;
        return e;
    }

    Statement statement() {
        Statement s;
        if (peek().kind == Tok::Name && peek(1).kind == Tok::Assign) {
            s.targetLoc = peek().loc;
            s.target = next().text;
            next();
        } else if (peek().kind == Tok::Keyword && peek(1).kind == Tok::Assign) {
            fail(peek(), "a variable name ('" + peek().text + "' is a reserved word)");
        }
        s.value = expression();
        return s;
    }

    ExprPtr expression() {
        Depth d(*this);
        return orExpr();
    }

    ExprPtr binary(BinaryOp op, ExprPtr left, ExprPtr right, const SourceLocation& loc) {
        auto e = node(ExprKind::Binary, loc);
        e->binary = op;
        e->items.push_back(std::move(left));
        e->items.push_back(std::move(right));
        return e;
    }

    ExprPtr orExpr() {
        auto left = andExpr();
        Chain chain(*this);
        while (isKeyword("or")) {
            chain.step();
            auto loc = next().loc;
            left = binary(BinaryOp::Or, std::move(left), andExpr(), loc);
        }
        return left;
    }
    ExprPtr andExpr() {
        auto left = notExpr();
        Chain chain(*this);
        while (isKeyword("and")) {
            chain.step();
            auto loc = next().loc;
            left = binary(BinaryOp::And, std::move(left), notExpr(), loc);
        }
        return left;
    }
    ExprPtr notExpr() {
        Depth d(*this);
        if (isKeyword("not")) {
            auto e = node(ExprKind::Unary, next().loc);
            e->unary = UnaryOp::Not;
            e->items.push_back(notExpr());
            return e;
        }
        return comparison();
    }
    ExprPtr comparison() {
        auto left = additive();
        BinaryOp op;
        switch (peek().kind) {
        case Tok::Eq:
            op = BinaryOp::Eq;
            break;
        case Tok::Ne:
            op = BinaryOp::Ne;
            break;
        case Tok::Lt:
            op = BinaryOp::Lt;
            break;
        case Tok::Le:
            op = BinaryOp::Le;
            break;
        case Tok::Gt:
            op = BinaryOp::Gt;
            break;
        case Tok::Ge:
            op = BinaryOp::Ge;
            break;
        default:
            if (isKeyword("in")) {
                op = BinaryOp::In;
            } else if (isKeyword("not") && isKeyword("in", 1)) {
                next();
                op = BinaryOp::NotIn;
            } else {
                return left;
            }
        }
        auto loc = next().loc;
        auto e = binary(op, std::move(left), additive(), loc);
        if (peek().kind >= Tok::Eq && peek().kind <= Tok::Ge)
            fail(peek(), "the end of the comparison (comparisons do not chain: write "
                         "x > 1 and x < 5)");
        return e;
    }
    ExprPtr additive() {
        auto left = term();
        Chain chain(*this);
        while (peek().kind == Tok::Plus || peek().kind == Tok::Minus) {
            chain.step();
            auto op = peek().kind == Tok::Plus ? BinaryOp::Add : BinaryOp::Sub;
            auto loc = next().loc;
            left = binary(op, std::move(left), term(), loc);
        }
        return left;
    }
    ExprPtr term() {
        auto left = unary();
        Chain chain(*this);
        while (peek().kind == Tok::Star || peek().kind == Tok::Slash) {
            chain.step();
            auto op = peek().kind == Tok::Star ? BinaryOp::Mul : BinaryOp::Div;
            auto loc = next().loc;
            left = binary(op, std::move(left), unary(), loc);
        }
        return left;
    }
    ExprPtr unary() {
        Depth d(*this);
        if (peek().kind == Tok::Minus) {
            auto e = node(ExprKind::Unary, next().loc);
            e->unary = UnaryOp::Negate;
            e->items.push_back(unary());
            return e;
        }
        return postfix();
    }
    ExprPtr postfix() {
        auto e = primary();
        Chain chain(*this);
        while (peek().kind == Tok::Dot) {
            chain.step();
            auto m = node(ExprKind::Member, next().loc);
            m->text = expect(Tok::Name, "a property name after '.', such as a.density").text;
            m->items.push_back(std::move(e));
            e = std::move(m);
        }
        return e;
    }

    ExprPtr primary() {
        const Token& t = peek();
        switch (t.kind) {
        case Tok::Number: {
            auto e = node(ExprKind::Number, t.loc);
            e->number = next().number;
            return e;
        }
        case Tok::String: {
            auto e = node(ExprKind::String, t.loc);
            e->text = next().text;
            return e;
        }
        case Tok::Name:
            return nameOrCall();
        case Tok::Keyword:
            if (t.text == "true" || t.text == "false") {
                auto e = node(ExprKind::Bool, t.loc);
                e->boolean = next().text == "true";
                return e;
            }
            if (t.text == "if")
                return ifExpr();
            fail(t, "a value (a number, a string, a name, a call or a bracket)");
        case Tok::LParen:
            return tuple();
        case Tok::LBracket:
            return list();
        case Tok::LBrace:
            return dict();
        default:
            fail(t, "a value (a number, a string, a name, a call or a bracket)");
        }
    }

    ExprPtr nameOrCall() {
        const Token& t = next();
        if (peek().kind != Tok::LParen) {
            auto e = node(ExprKind::Name, t.loc);
            e->text = t.text;
            return e;
        }
        auto e = node(ExprKind::Call, t.loc);
        e->text = t.text;
        next();
        bool named = false;
        while (peek().kind != Tok::RParen) {
            Argument a;
            if (peek().kind == Tok::Name && peek(1).kind == Tok::Assign) {
                a.nameLoc = peek().loc;
                a.name = next().text;
                next();
                named = true;
            } else if (named) {
                fail(peek(), "a named argument (name = value): positional arguments come "
                             "before named ones");
            }
            a.value = expression();
            if (!a.name.empty())
                for (const auto& b : e->args)
                    if (b.name == a.name)
                        throw ParseError(a.nameLoc.str() + ": the argument '" + a.name +
                                         "' is given twice; expected each name once");
            e->args.push_back(std::move(a));
            if (peek().kind != Tok::Comma)
                break;
            next();
        }
        expect(Tok::RParen, "',' or ')' closing the arguments of " + e->text + "(");
        return e;
    }

    ExprPtr ifExpr() {
        auto e = node(ExprKind::If, next().loc);
        expect(Tok::LParen, "'(' after if: if(condition, then, else)");
        e->items.push_back(expression());
        expect(Tok::Comma, "',' after the condition of if(condition, then, else)");
        e->items.push_back(expression());
        expect(Tok::Comma, "',' after the then-value of if(condition, then, else)");
        e->items.push_back(expression());
        expect(Tok::RParen, "')' closing if(condition, then, else)");
        return e;
    }

    ExprPtr tuple() {
        auto loc = next().loc;
        Depth d(*this);
        auto first = expression();
        if (peek().kind == Tok::RParen) {
            next();
            return first; // a parenthesised expression
        }
        auto e = node(ExprKind::Tuple, loc);
        e->items.push_back(std::move(first));
        while (peek().kind == Tok::Comma) {
            next();
            if (peek().kind == Tok::RParen)
                break;
            e->items.push_back(expression());
        }
        expect(Tok::RParen, "',' or ')' closing the point (x, y) or (x, y, z)");
        return e;
    }

    ExprPtr list() {
        auto e = node(ExprKind::List, next().loc);
        Depth d(*this);
        while (peek().kind != Tok::RBracket) {
            e->items.push_back(expression());
            if (peek().kind != Tok::Comma)
                break;
            next();
        }
        expect(Tok::RBracket, "',' or ']' closing the list");
        return e;
    }

    ExprPtr dict() {
        auto e = node(ExprKind::Dict, next().loc);
        Depth d(*this);
        while (peek().kind != Tok::RBrace) {
            e->items.push_back(expression());
            expect(Tok::Colon, "':' between a key and its value, as in {\"klei\": \"clay\"}");
            e->items.push_back(expression());
            if (peek().kind != Tok::Comma)
                break;
            next();
        }
        expect(Tok::RBrace, "',' or '}' closing the dictionary");
        return e;
    }

    std::vector<Token> m_tokens;
    ParseLimits m_limits;
    std::size_t m_pos = 0;
    std::size_t m_depth = 0;
};

} // namespace

Program parseScript(std::string_view text, const std::string& fileName, const ParseLimits& limits) {
    if (text.size() > limits.maxBytes)
        throw ParseError(fileName + ": the script has " + std::to_string(text.size()) +
                         " bytes; expected at most " + std::to_string(limits.maxBytes) +
                         " (split it, or keep data in files)");
    Program p;
    p.fileName = fileName;
    p.statements = Parser(detail::tokenize(text, fileName), limits).program();
    return p;
}

} // namespace strata::script
