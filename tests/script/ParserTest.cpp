// The lexer and parser: every form of the language, located errors, bounds.

#include "strata/script/Parser.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace strata;
using namespace strata::script;

namespace {

std::string parseError(const std::string& text) {
    try {
        parseScript(text, "t.sma");
    } catch (const ParseError& e) {
        return e.what();
    }
    return "";
}

const Expr& rhs(const Program& p, std::size_t k = 0) { return *p.statements.at(k).value; }

} // namespace

TEST(ScriptParserTest, readsTheIssueExamples) {
    const char* text = R"(# comments; statements end at the line end
m = load("samples/geotop_sample.nc")                  # any format
s = load("model.nc", var = "strat", legend = "units.csv")
sand = reclass(m, {"zand fijn": "sand", "zand midden": "sand", "zand grof": "sand"}, default = "other")
wet = overlay(m, w, if(b == "water", b, a))
x = section(m, from = (98050, 486050), to = (105950, 491950))
save(surface(m, "klei", "top"), "out/klei_top.tif")
ok = a.density > 1800 and not (b in ["a", "b"]) or c != "x"
)";
    auto p = parseScript(text, "ex.sma");
    ASSERT_EQ(p.statements.size(), 7u);
    EXPECT_EQ(p.statements[0].target, "m");
    EXPECT_EQ(rhs(p).kind, ExprKind::Call);
    EXPECT_EQ(rhs(p).text, "load");
    EXPECT_EQ(rhs(p).loc.str(), "ex.sma:2:5");
    EXPECT_EQ(rhs(p, 1).args.at(1).name, "var");
    EXPECT_EQ(rhs(p, 2).args.at(1).value->kind, ExprKind::Dict);
    EXPECT_EQ(rhs(p, 2).args.at(1).value->items.size(), 6u);
    const Expr& rule = *rhs(p, 3).args.at(2).value;
    EXPECT_EQ(rule.kind, ExprKind::If);
    EXPECT_EQ(rule.items[0]->binary, BinaryOp::Eq);
    EXPECT_EQ(rhs(p, 4).args.at(1).value->kind, ExprKind::Tuple);
    EXPECT_TRUE(p.statements[5].target.empty());
    const Expr& cond = rhs(p, 6);
    EXPECT_EQ(cond.binary, BinaryOp::Or); // or binds loosest
    EXPECT_EQ(cond.items[0]->binary, BinaryOp::And);
    EXPECT_EQ(cond.items[0]->items[0]->binary, BinaryOp::Gt);
    EXPECT_EQ(cond.items[0]->items[0]->items[0]->kind, ExprKind::Member);
    EXPECT_EQ(cond.items[0]->items[1]->kind, ExprKind::Unary);
}

TEST(ScriptParserTest, arithmeticHasUsualPrecedence) {
    auto p = parseScript("x = 1 + 2 * -3 - 4 / 2", "t");
    const Expr& e = rhs(p);
    EXPECT_EQ(e.binary, BinaryOp::Sub);
    EXPECT_EQ(e.items[0]->binary, BinaryOp::Add);
    EXPECT_EQ(e.items[0]->items[1]->binary, BinaryOp::Mul);
    EXPECT_EQ(e.items[0]->items[1]->items[1]->kind, ExprKind::Unary);
    EXPECT_EQ(e.items[1]->binary, BinaryOp::Div);
}

TEST(ScriptParserTest, literalsAndEscapes) {
    auto p = parseScript("s = \"a\\\"b\\n\\t\\\\\" ; t = 'x\\'y'; n = 1.5e3; m = .25; b = true\n"
                         "q = x not in [1, 2,]\n",
                         "t");
    ASSERT_EQ(p.statements.size(), 6u);
    EXPECT_EQ(rhs(p).text, "a\"b\n\t\\");
    EXPECT_EQ(rhs(p, 1).text, "x'y");
    EXPECT_EQ(rhs(p, 2).number, 1500.0);
    EXPECT_EQ(rhs(p, 3).number, 0.25);
    EXPECT_TRUE(rhs(p, 4).boolean);
    EXPECT_EQ(rhs(p, 5).binary, BinaryOp::NotIn);
    EXPECT_EQ(rhs(p, 5).items[1]->items.size(), 2u);
}

TEST(ScriptParserTest, newlinesInsideBracketsContinueTheStatement) {
    auto p = parseScript("d = {\n  \"klei\": \"clay\",\n  \"veen\": \"peat\"\n}\n\n# end\n", "t");
    ASSERT_EQ(p.statements.size(), 1u);
    EXPECT_EQ(rhs(p).items.size(), 4u);
}

TEST(ScriptParserTest, emptyScriptHasNoStatements) {
    EXPECT_TRUE(parseScript("", "t").statements.empty());
    EXPECT_TRUE(parseScript("\n# only a comment\n;;\n", "t").statements.empty());
}

TEST(ScriptParserTest, errorsNameLineColumnAndWhatWasExpected) {
    EXPECT_EQ(parseError("m = load(\"a.nc\"\nx = 1"),
              "t.sma:2:1: found the name 'x'; expected ',' or ')' closing the arguments of load(");
    EXPECT_EQ(parseError("x = \"open"),
              "t.sma:1:5: the string is not closed; expected \" before the end of the line");
    EXPECT_EQ(parseError("x = 1 +"),
              "t.sma:1:8: found the end of the statement; expected a value (a number, a "
              "string, a name, a call or a bracket)");
    EXPECT_EQ(parseError("x = 3abc"),
              "t.sma:1:5: '3a' is not a number; expected digits, a decimal point and an "
              "exponent such as 1.5e3");
    EXPECT_EQ(parseError("\n  x = 1 $"), "t.sma:2:9: unexpected character '$' (text outside "
                                         "quotes is names, numbers and operators); expected a "
                                         "statement such as m = load(\"model.nc\")");
    EXPECT_EQ(parseError("x = \"a\\q\""),
              "t.sma:1:7: unknown escape '\\q' in a string; expected \\n, \\t, \\\\, \\\" or \\'");
    EXPECT_EQ(parseError("f(a = 1, 2)"), "t.sma:1:10: found the number 2; expected a named "
                                         "argument (name = value): positional arguments come "
                                         "before named ones");
    EXPECT_EQ(parseError("f(a = 1, a = 2)"),
              "t.sma:1:10: the argument 'a' is given twice; expected each name once");
    EXPECT_EQ(parseError("x = 1 < 2 < 3"), "t.sma:1:11: found '<'; expected the end of the "
                                           "comparison (comparisons do not chain: write x > 1 "
                                           "and x < 5)");
    EXPECT_EQ(parseError("x = 1 2"), "t.sma:1:7: found the number 2; expected an operator, or "
                                     "the end of the statement (a new line or ';')");
    EXPECT_EQ(parseError("if = 2"),
              "t.sma:1:1: found the word 'if'; expected a variable name ('if' is a reserved word)");
    EXPECT_EQ(
        parseError("x = if(a, b)"),
        "t.sma:1:12: found ')'; expected ',' after the then-value of if(condition, then, else)");
    EXPECT_EQ(parseError("x = !a"), "t.sma:1:5: '!' alone is not an operator; expected '!=' or "
                                    "the word not");
}

TEST(ScriptParserTest, boundsNestingAndSize) {
    std::string deep = "x = " + std::string(500, '(') + "1" + std::string(500, ')');
    EXPECT_NE(parseError(deep).find("expressions nest deeper than 200 levels"), std::string::npos);
    std::string chain = "x = 1";
    for (int k = 0; k < 1000; ++k)
        chain += " + 1";
    EXPECT_NE(parseError(chain).find("nest deeper"), std::string::npos);
    std::string negs = "x = " + std::string(1000, '-') + "1";
    EXPECT_NE(parseError(negs).find("nest deeper"), std::string::npos);
    std::string ok = "x = 1";
    for (int k = 0; k < 100; ++k)
        ok += " + 1";
    EXPECT_NO_THROW(parseScript(ok, "t"));
    EXPECT_EQ(parseError("x = " + std::string(300, 'n')),
              "t.sma:1:5: a name of 300 characters; expected at most 256");
    ParseLimits small;
    small.maxBytes = 10;
    try {
        parseScript("x = 12345678901", "big.sma", small);
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_STREQ(e.what(), "big.sma: the script has 15 bytes; expected at most 10 (split "
                               "it, or keep data in files)");
    }
}

TEST(ScriptParserTest, nonAsciiOutsideStringsIsReportedAsBytes) {
    EXPECT_NE(parseError("x = \xC3\xA9").find("t.sma:1:5: unexpected character byte 195"),
              std::string::npos);
    auto p = parseScript("x = \"zand \xC3\xA9\"", "t"); // UTF-8 inside strings is kept
    EXPECT_EQ(rhs(p).text, "zand \xC3\xA9");
}
