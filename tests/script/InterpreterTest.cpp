// The interpreter: values, operators, --set values, runtime errors with their place.

#include "ScriptTestUtil.hpp"

#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;
using script::Type;
using script::Value;

TEST(ScriptInterpreterTest, arithmeticStringsAndConditions) {
    auto r = runText("x = 1 + 2 * 3 - 4 / 2\n"
                     "s = \"out\" + \"/\" + x + \".nc\"\n"
                     "b = x > 4 and not (x == 6) or false\n"
                     "c = \"klei\" in [\"veen\", \"klei\"]\n"
                     "d = 3 not in [1, 2]\n"
                     "e = if(x >= 5, \"big\", \"small\")\n"
                     "f = -(-x)\n"
                     "print(x, s, b, c, d, e, (1, 2.5), [1, \"a\"], {\"k\": true})\n");
    EXPECT_EQ(r.vars.at("x").asNumber(), 5.0);
    EXPECT_EQ(r.vars.at("s").asString(), "out/5.nc");
    EXPECT_TRUE(r.vars.at("b").asBool());
    EXPECT_TRUE(r.vars.at("c").asBool());
    EXPECT_TRUE(r.vars.at("d").asBool());
    EXPECT_EQ(r.vars.at("e").asString(), "big");
    EXPECT_EQ(r.vars.at("f").asNumber(), 5.0);
    EXPECT_EQ(r.output, "5 out/5.nc true true true big (1, 2.5) [1, \"a\"] {\"k\": true}\n");
}

TEST(ScriptInterpreterTest, ifAndAndOrEvaluateOnlyWhatTheyNeed) {
    // The untaken branch would fail at run time (a point where a model is needed).
    auto r = runText("x = if(true, 1, generalize(m, factor = 0))\n"
                     "y = false and \"1\" in materials(generalize(m, factor = 0))\n",
                     modelVars());
    EXPECT_EQ(r.vars.at("x").asNumber(), 1.0);
    EXPECT_FALSE(r.vars.at("y").asBool());
    EXPECT_EQ(scriptError("x = if(false, 1, generalize(m, factor = 0))", modelVars()),
              "t.sma:1:41: generalize: factor = 0 must be a whole number from 1 to 1048576");
}

TEST(ScriptInterpreterTest, setValuesAreNumbersWhenTheyReadAsNumbers) {
    EXPECT_EQ(script::parseSetValue("3").type(), Type::Number);
    EXPECT_EQ(script::parseSetValue("-2.5e3").asNumber(), -2500.0);
    EXPECT_EQ(script::parseSetValue("results/run1").asString(), "results/run1");
    EXPECT_EQ(script::parseSetValue("3m").type(), Type::String);
    EXPECT_EQ(script::parseSetValue("").type(), Type::String);
    auto r = runText("y = n * 2\nz = out + \"/x\"",
                     {{"n", script::parseSetValue("21")}, {"out", script::parseSetValue("o")}});
    EXPECT_EQ(r.vars.at("y").asNumber(), 42.0);
    EXPECT_EQ(r.vars.at("z").asString(), "o/x");
}

TEST(ScriptInterpreterTest, runtimeErrorsCarryTheCallsPlace) {
    // The type of y depends on a branch, so only the run can tell.
    std::string e = scriptError("y = if(1 > 2, m, 3)\ng = materials(y)", modelVars());
    EXPECT_EQ(e, "t.sma:2:15: the argument 'model' of materials() must be stacks or image, "
                 "not number");
}

TEST(ScriptInterpreterTest, describesEveryKindOfValue) {
    EXPECT_EQ(script::describeValue(Value::number(0.1)), "0.1");
    EXPECT_EQ(script::describeValue(Value()), "nothing");
    EXPECT_EQ(script::describeValue(Value::list({Value::string("a"), Value::boolean(false)})),
              "[\"a\", false]");
}
