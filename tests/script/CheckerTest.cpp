// The checker: every problem it can see is reported, located, before anything runs.

#include "ScriptTestUtil.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

TEST(ScriptCheckerTest, unknownNamesSuggestTheNearest) {
    EXPECT_EQ(checkError("x = 1\nprint(xx + y)"),
              "t.sma:2:7: unknown variable 'xx' (did you mean 'x'?); expected a variable "
              "assigned above, or one given with --set xx=VALUE");
    EXPECT_EQ(checkError("g = generalise(m, factor = 2)", modelVars()),
              "t.sma:1:5: unknown function 'generalise' (did you mean 'generalize'?); expected "
              "one of the functions listed by strata calc --help");
    EXPECT_EQ(checkError("g = generalize(m, facter = 2)", modelVars()),
              "t.sma:1:19: generalize() has no argument 'facter' (did you mean 'factor'?); "
              "expected generalize(model: stacks, factor: number = 2, factor_y: number = "
              "factor, rule: string = \"majority\") -> stacks");
    EXPECT_EQ(checkError("print(qwertyuiop)"),
              "t.sma:1:7: unknown variable 'qwertyuiop'; expected a variable assigned above, or "
              "one given with --set qwertyuiop=VALUE");
}

TEST(ScriptCheckerTest, typeErrorsNameTheArgumentAndBothTypes) {
    auto vars = modelVars();
    EXPECT_EQ(checkError("d = distance(m, \"2\")\ng = generalize(d)", vars),
              "t.sma:2:16: the argument 'model' of generalize() must be stacks, not points (the "
              "model)");
    EXPECT_EQ(checkError("g = generalize(m, factor = \"2\")", vars),
              "t.sma:1:28: the argument 'factor' of generalize() must be number, not string "
              "(input cells per output cell along x and y, a whole number >= 1)");
    EXPECT_EQ(checkError("x = 1 + true"), "t.sma:1:7: '+' adds numbers or joins strings, not "
                                          "number and bool");
    EXPECT_EQ(checkError("x = if(1, 2, 3)"),
              "t.sma:1:8: the condition of if() must be bool, not number");
    EXPECT_EQ(checkError("x = (1, \"a\")"),
              "t.sma:1:9: a point's coordinate must be number, not string");
    EXPECT_EQ(checkError("x = (1, 2, 3, 4)"), "t.sma:1:5: a point has 2 or 3 coordinates, this "
                                              "one 4; expected (x, y) or (x, y, z)");
    EXPECT_EQ(checkError("x = print(1)"),
              "t.sma:1:1: 'x' would be nothing: print() returns no value; expected a call "
              "that computes something");
    EXPECT_EQ(checkError("x = m.density", vars),
              "t.sma:1:6: '.density' reads a property of a per-piece material; expected it "
              "inside a rule, as in overlay(m, w, if(a.density > 1800, a, b))");
    EXPECT_EQ(checkError("x = print"), "t.sma:1:5: 'print' is a function; expected a call, "
                                       "print(...)");
}

TEST(ScriptCheckerTest, missingAndSurplusArguments) {
    auto vars = modelVars();
    EXPECT_EQ(checkError("r = remove(m)", vars),
              "t.sma:1:5: remove() is missing the argument 'material' (the material to "
              "remove); expected remove(model: stacks, material: string, collapse: bool = "
              "false) -> stacks");
    EXPECT_EQ(checkError("r = remove(m, \"klei\", true, 4)", vars),
              "t.sma:1:29: remove() takes at most 3 positional arguments, this is one more; "
              "expected remove(model: stacks, material: string, collapse: bool = false) -> "
              "stacks");
    EXPECT_EQ(checkError("w = overlay(m, if(a == \"1\", a, a))", vars),
              "t.sma:1:5: overlay() needs at least 2 values for 'inputs'; expected "
              "overlay(inputs: stacks..., rule: rule, properties: bool = false) -> stacks");
    EXPECT_EQ(checkError("r = remove(m, \"1\", material = \"2\")", vars),
              "t.sma:1:20: the argument 'material' of remove() is already given by position; "
              "expected it once");
}

TEST(ScriptCheckerTest, rulesSeeOnlyTheirOperandsAndScalars) {
    auto vars = modelVars();
    EXPECT_EQ(checkError("w = overlay(m, m, if(c == \"1\", a, b))", vars),
              "t.sma:1:22: unknown name 'c' (did you mean 'a'?); expected a variable or a "
              "per-piece material a or b");
    EXPECT_EQ(checkError("w = overlay(m, m, if(a == \"1\", m, b))", vars),
              "t.sma:1:32: a rule can use variables holding numbers, strings or bools; 'm' "
              "holds stacks");
    EXPECT_EQ(checkError("w = overlay(m, m, if(a == \"1\", print(1), b))", vars),
              "t.sma:1:32: a rule is evaluated per piece and cannot call print(); expected "
              "if(), comparisons, and/or/not, in, and a.property");
    EXPECT_EQ(checkError("w = overlay(m, m, a.density > 3)", vars),
              "t.sma:1:19: the rule of overlay() yields bool; expected string or material per "
              "piece (the material of each piece: a, b, ... or a name)");
    EXPECT_EQ(checkError("name = \"x\"; w = overlay(m, m, if(a.density > 3 and b != name, a, "
                         "\"new\"))",
                         vars),
              "");
}

TEST(ScriptCheckerTest, nothingRunsWhenALaterStatementIsWrong) {
    std::ostringstream out;
    auto program = script::parseScript("print(\"first\")\nx = 1 + \"a\" * 2\n", "t.sma");
    EXPECT_THROW(script::checkProgram(program, script::standardFunctions(), {}), ParseError);
    // runText checks first: the print on line 1 must not have happened.
    try {
        runText("print(\"first\")\nx = undefined_thing\n");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("t.sma:2:5"), std::string::npos);
    }
}

TEST(ScriptCheckerTest, setVariablesHaveTheirTypes) {
    Vars vars{{"out", script::parseSetValue("results")}, {"n", script::parseSetValue("3")}};
    EXPECT_EQ(checkError("x = n + 1; y = out + \"/a.nc\"", vars), "");
    EXPECT_EQ(checkError("x = n and true", vars),
              "t.sma:1:5: the left of 'and' must be bool, not number");
    auto types =
        script::checkProgram(script::parseScript("x = n * 2; y = if(x > 1, \"a\", 2)", "t"),
                             script::standardFunctions(), script::typesOf(vars));
    EXPECT_EQ(types.at("x"), script::bit(script::Type::Number));
    EXPECT_EQ(script::typeSetName(types.at("y")), "number or string");
}
