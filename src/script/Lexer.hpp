#pragma once
// Tokens of the script language (private to the parser).

#include "strata/util/SourceLocation.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace strata::script::detail {

/// Kinds of token.
enum class Tok {
    Number,
    String,
    Name,
    Keyword, // Keyword: and or not in true false if
    LParen,
    RParen,
    LBracket,
    RBracket,
    LBrace,
    RBrace,
    Comma,
    Colon,
    Dot,
    Assign,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    Plus,
    Minus,
    Star,
    Slash,
    End, // end of a statement: a newline or ';' outside brackets
    Eof,
};

/// One token.
struct Token {
    Tok kind = Tok::Eof; ///< what it is
    std::string text;    ///< Name/Keyword: the word; String: the decoded value; else as written
    double number = 0.0; ///< Number: the value
    SourceLocation loc;  ///< where it starts
};

/// Split a script into tokens; newlines inside (), [] and {} do not end a statement. Throws
/// ParseError with file:line:column for a bad character, string or number.
std::vector<Token> tokenize(std::string_view text, const std::string& fileName);

/// How a token kind reads in a message ("')'", "a string", "the end of the line").
std::string describe(const Token& token);

} // namespace strata::script::detail
