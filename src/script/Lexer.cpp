// The tokenizer of the script language: one pass, byte columns, located errors.

#include "Lexer.hpp"

#include "strata/util/Error.hpp"

#include <charconv>
#include <cstdint>

namespace strata::script::detail {

namespace {

constexpr std::size_t kMaxNameBytes = 256;

bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentChar(char c) { return isIdentStart(c) || isDigit(c); }

bool isKeyword(std::string_view w) {
    return w == "and" || w == "or" || w == "not" || w == "in" || w == "true" || w == "false" ||
           w == "if";
}

class Lexer {
  public:
    Lexer(std::string_view text, const std::string& fileName) : m_text(text), m_file(fileName) {}

    std::vector<Token> run() {
        std::vector<Token> out;
        while (m_pos < m_text.size()) {
            char c = m_text[m_pos];
            if (c == ' ' || c == '\t' || c == '\r') {
                advance();
            } else if (c == '#') {
                while (m_pos < m_text.size() && m_text[m_pos] != '\n')
                    advance();
            } else if (c == '\n' || c == ';') {
                if (c == ';' || m_depth == 0)
                    pushEnd(out, here());
                advance();
                if (c == '\n')
                    newLine();
            } else if (isDigit(c) ||
                       (c == '.' && m_pos + 1 < m_text.size() && isDigit(m_text[m_pos + 1]))) {
                out.push_back(number());
            } else if (isIdentStart(c)) {
                Token t{Tok::Name, {}, 0.0, here()};
                while (m_pos < m_text.size() && isIdentChar(m_text[m_pos]))
                    t.text += take();
                // Suggestions compare names pairwise; a bound keeps that cheap on any input.
                if (t.text.size() > kMaxNameBytes)
                    fail(t.loc, "a name of " + std::to_string(t.text.size()) +
                                    " characters; expected at most " +
                                    std::to_string(kMaxNameBytes));
                if (isKeyword(t.text))
                    t.kind = Tok::Keyword;
                out.push_back(std::move(t));
            } else if (c == '"' || c == '\'') {
                out.push_back(string());
            } else {
                out.push_back(punctuation());
            }
        }
        pushEnd(out, here());
        out.push_back({Tok::Eof, {}, 0.0, here()});
        return out;
    }

  private:
    SourceLocation here() const { return {m_file, m_line, m_column}; }
    void advance() { ++m_pos, ++m_column; }
    char take() {
        char c = m_text[m_pos];
        advance();
        return c;
    }
    void newLine() { ++m_line, m_column = 1; }
    [[noreturn]] void fail(const SourceLocation& at, const std::string& what) const {
        throw ParseError(at.str() + ": " + what);
    }
    static void pushEnd(std::vector<Token>& out, SourceLocation at) {
        if (!out.empty() && out.back().kind != Tok::End)
            out.push_back({Tok::End, {}, 0.0, at});
    }

    Token number() {
        Token t{Tok::Number, {}, 0.0, here()};
        std::size_t start = m_pos;
        while (m_pos < m_text.size() && isDigit(m_text[m_pos]))
            advance();
        if (m_pos < m_text.size() && m_text[m_pos] == '.') {
            advance();
            while (m_pos < m_text.size() && isDigit(m_text[m_pos]))
                advance();
        }
        if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
            std::size_t save = m_pos;
            advance();
            if (m_pos < m_text.size() && (m_text[m_pos] == '+' || m_text[m_pos] == '-'))
                advance();
            if (m_pos < m_text.size() && isDigit(m_text[m_pos])) {
                while (m_pos < m_text.size() && isDigit(m_text[m_pos]))
                    advance();
            } else {
                m_column -= std::uint32_t(m_pos - save);
                m_pos = save;
            }
        }
        t.text = std::string(m_text.substr(start, m_pos - start));
        if (m_pos < m_text.size() && isIdentChar(m_text[m_pos]))
            fail(t.loc, "'" + t.text + m_text[m_pos] +
                            "' is not a number; expected digits, "
                            "a decimal point and an exponent such as 1.5e3");
        auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), t.number);
        if (r.ec != std::errc())
            fail(t.loc, "the number " + t.text +
                            " is out of range; expected a number of at "
                            "most about 1.8e308");
        return t;
    }

    Token string() {
        Token t{Tok::String, {}, 0.0, here()};
        char quote = take();
        for (;;) {
            if (m_pos >= m_text.size() || m_text[m_pos] == '\n')
                fail(t.loc, "the string is not closed; expected " + std::string(1, quote) +
                                " before the end of the line");
            char c = take();
            if (c == quote)
                break;
            if (c != '\\') {
                t.text += c;
                continue;
            }
            SourceLocation at{m_file, m_line, m_column - 1};
            char e = m_pos < m_text.size() ? m_text[m_pos] : '\0';
            switch (e) {
            case 'n':
                t.text += '\n';
                break;
            case 't':
                t.text += '\t';
                break;
            case '\\':
                t.text += '\\';
                break;
            case '"':
                t.text += '"';
                break;
            case '\'':
                t.text += '\'';
                break;
            default:
                fail(at, std::string("unknown escape '\\") + (e >= ' ' && e < 127 ? e : '?') +
                             "' in a string; expected \\n, \\t, \\\\, \\\" or \\'");
            }
            advance();
        }
        return t;
    }

    Token punctuation() {
        Token t{Tok::Eof, {}, 0.0, here()};
        char c = take();
        char next = m_pos < m_text.size() ? m_text[m_pos] : '\0';
        auto two = [&](Tok kind) {
            advance();
            t.kind = kind;
            t.text = std::string{c, next};
        };
        t.text = std::string(1, c);
        switch (c) {
        case '(':
            t.kind = Tok::LParen, ++m_depth;
            break;
        case '[':
            t.kind = Tok::LBracket, ++m_depth;
            break;
        case '{':
            t.kind = Tok::LBrace, ++m_depth;
            break;
        case ')':
            t.kind = Tok::RParen, m_depth -= m_depth > 0;
            break;
        case ']':
            t.kind = Tok::RBracket, m_depth -= m_depth > 0;
            break;
        case '}':
            t.kind = Tok::RBrace, m_depth -= m_depth > 0;
            break;
        case ',':
            t.kind = Tok::Comma;
            break;
        case ':':
            t.kind = Tok::Colon;
            break;
        case '.':
            t.kind = Tok::Dot;
            break;
        case '+':
            t.kind = Tok::Plus;
            break;
        case '-':
            t.kind = Tok::Minus;
            break;
        case '*':
            t.kind = Tok::Star;
            break;
        case '/':
            t.kind = Tok::Slash;
            break;
        case '=':
            next == '=' ? two(Tok::Eq) : void(t.kind = Tok::Assign);
            break;
        case '<':
            next == '=' ? two(Tok::Le) : void(t.kind = Tok::Lt);
            break;
        case '>':
            next == '=' ? two(Tok::Ge) : void(t.kind = Tok::Gt);
            break;
        case '!':
            if (next == '=') {
                two(Tok::Ne);
                break;
            }
            fail(t.loc, "'!' alone is not an operator; expected '!=' or the word not");
        default: {
            unsigned char u = static_cast<unsigned char>(c);
            std::string shown = u >= 32 && u < 127 ? "'" + std::string(1, c) + "'"
                                                   : "byte " + std::to_string(unsigned(u));
            fail(t.loc, "unexpected character " + shown +
                            " (text outside quotes is names, "
                            "numbers and operators); expected a statement such as "
                            "m = load(\"model.nc\")");
        }
        }
        return t;
    }

    std::string_view m_text;
    std::string m_file;
    std::size_t m_pos = 0;
    std::uint32_t m_line = 1, m_column = 1;
    std::size_t m_depth = 0;
};

} // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& fileName) {
    return Lexer(text, fileName).run();
}

std::string describe(const Token& t) {
    switch (t.kind) {
    case Tok::Number:
        return "the number " + t.text;
    case Tok::String:
        return "a string";
    case Tok::Name:
        return "the name '" + t.text + "'";
    case Tok::Keyword:
        return "the word '" + t.text + "'";
    case Tok::End:
        return "the end of the statement";
    case Tok::Eof:
        return "the end of the script";
    default:
        return "'" + t.text + "'";
    }
}

} // namespace strata::script::detail
