// Compiled rules: results per material combination, tabulation, properties, located errors.

#include "strata/script/Rule.hpp"
#include "strata/script/Parser.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace strata;
using namespace strata::script;

namespace {
MaterialTable table(const std::vector<std::string>& names) {
    MaterialTable t;
    for (std::size_t k = 0; k < names.size(); ++k)
        t.add({names[k], std::to_string(k + 1), std::nullopt});
    return t;
}

// The rule expression of `text` (the right side of `r = ...`), kept alive with its program.
struct RuleText {
    explicit RuleText(const std::string& text) : program(parseScript("r = " + text, "t.sma")) {}
    const Expr& expr() const { return *program.statements.at(0).value; }
    Program program;
};

std::string compileError(const std::string& text, const std::vector<RuleOperand>& operands,
                         const std::map<std::string, Value>& vars = {}) {
    RuleText rule(text);
    std::vector<const MaterialTable*> tables;
    for (const auto& op : operands)
        tables.push_back(op.materials);
    auto merged = mergeOperandMaterials(tables);
    try {
        CompiledRule r(rule.expr(), operands, merged, vars);
    } catch (const ValueError& e) {
        return e.what();
    }
    return "";
}

std::string nameOf(const MaterialTable& t, MaterialId id) { return t.at(id).name; }
} // namespace

TEST(ScriptRuleTest, thesisEquationWaterWinsOverGround) {
    auto ground = table({"air", "ground"});
    auto water = table({"water"});
    RuleText text("if(b == \"water\", b, a)");
    std::vector<const MaterialTable*> tables{&ground, &water};
    auto merged = mergeOperandMaterials(tables);
    CompiledRule rule(text.expr(), {{&ground, {}}, {&water, {}}}, merged, {});
    EXPECT_TRUE(rule.isTabulated());
    EXPECT_FALSE(rule.usesProperties());
    for (MaterialId a = 0; a < ground.size(); ++a)
        for (MaterialId b = 0; b < water.size(); ++b) {
            std::vector<MaterialId> ids{a, b};
            std::string want = b == 1 ? "water" : ground.at(a).name;
            EXPECT_EQ(nameOf(merged.table, rule.evaluate(ids)), want) << a << " " << b;
        }
}

TEST(ScriptRuleTest, tabulatedResultsEqualTheRuleForEveryCombination) {
    auto t1 = table({"klei", "zand", "veen", "grind"});
    auto t2 = table({"zand", "klei"});
    auto t3 = table({"1", "2", "3"});
    std::vector<const MaterialTable*> tables{&t1, &t2, &t3};
    auto merged = mergeOperandMaterials(tables);
    // "zand" and "klei" of t2 have other codes than t1's, so they are distinct materials.
    EXPECT_EQ(merged.table.size(), 1u + 4 + 2 + 3);
    RuleText text("if(a == b, \"same\", if(c in [\"1\", \"2\"] and not (a == \"veen\"), c, "
                  "if(n > 2, a, \"none\")))");
    std::map<std::string, Value> vars{{"n", Value::number(3)}};
    CompiledRule rule(text.expr(), {{&t1, {}}, {&t2, {}}, {&t3, {}}}, merged, vars);
    ASSERT_TRUE(rule.isTabulated());
    for (MaterialId a = 0; a < t1.size(); ++a)
        for (MaterialId b = 0; b < t2.size(); ++b)
            for (MaterialId c = 0; c < t3.size(); ++c) {
                std::vector<MaterialId> ids{a, b, c};
                // a == b compares result materials: equal only for unknown with unknown.
                std::string want = (a == 0 && b == 0) ? "same"
                                   : ((c == 1 || c == 2) && t1.at(a).name != "veen")
                                       ? t3.at(c).name
                                       : t1.at(a).name;
                EXPECT_EQ(nameOf(merged.table, rule.evaluate(ids)), want);
            }
}

TEST(ScriptRuleTest, propertiesAreReadPerPiece) {
    auto t = table({"klei", "zand"});
    RuleText text("if(a.density > 1800 and a.porosity < 0.3, \"dense\", a)");
    std::vector<const MaterialTable*> tables{&t};
    auto merged = mergeOperandMaterials(tables);
    CompiledRule rule(text.expr(), {{&t, {"porosity", "density"}}}, merged, {});
    EXPECT_TRUE(rule.usesProperties());
    EXPECT_FALSE(rule.isTabulated());
    std::vector<MaterialId> ids{1};
    std::vector<float> dense{0.2f, 1900.0f}, light{0.2f, 1500.0f};
    std::vector<std::span<const float>> p1{dense}, p2{light}, none{std::span<const float>()};
    EXPECT_EQ(nameOf(merged.table, rule.evaluate(ids, p1)), "dense");
    EXPECT_EQ(nameOf(merged.table, rule.evaluate(ids, p2)), "klei");
    // No interval of the operand on the piece: the property is NaN, comparisons are false.
    EXPECT_EQ(nameOf(merged.table, rule.evaluate(ids, none)), "klei");
}

TEST(ScriptRuleTest, namesTheOperandsDoNotHaveAreLocatedErrors) {
    auto t = table({"klei", "zand fijn"});
    std::vector<RuleOperand> ops{{&t, {"density"}}, {&t, {}}};
    EXPECT_EQ(compileError("if(a == \"zand fjin\", b, a)", ops),
              "t.sma:1:13: operand a: no material is called \"zand fjin\"; did you mean \"zand "
              "fijn\"?");
    EXPECT_NE(compileError("if(b in [\"klei\", \"veen\"], b, a)", ops)
                  .find("t.sma:1:22: operand b: no material is called \"veen\""),
              std::string::npos);
    EXPECT_EQ(compileError("if(a.densty > 1, a, b)", ops),
              "t.sma:1:9: operand a has no property 'densty' (did you mean 'density'?); "
              "expected one of its property columns: density");
    EXPECT_EQ(compileError("if(b.density > 1, a, b)", ops),
              "t.sma:1:9: operand b has no property 'density'; expected one of its property "
              "columns (it has none)");
    EXPECT_EQ(compileError("if(a == \"klei\", 1, b)", ops),
              "t.sma:1:5: the rule yields a number or a condition for some piece; expected a "
              "material (a, b, ...) or a material name");
}

TEST(ScriptRuleTest, newNamesBecomeMaterialsAndCodesNameMaterials) {
    auto t = table({"klei", "zand"});
    RuleText text("if(a == \"2\", \"sand\", if(a == \"unknown\", \"air\", a))");
    std::vector<const MaterialTable*> tables{&t};
    auto merged = mergeOperandMaterials(tables);
    CompiledRule rule(text.expr(), {{&t, {}}}, merged, {});
    ASSERT_EQ(merged.table.size(), 5u); // unknown, klei, zand, sand, air
    std::vector<MaterialId> zand{2}, unknown{0}, klei{1};
    EXPECT_EQ(nameOf(merged.table, rule.evaluate(zand)), "sand"); // "2" is zand's code
    EXPECT_EQ(nameOf(merged.table, rule.evaluate(unknown)), "air");
    EXPECT_EQ(nameOf(merged.table, rule.evaluate(klei)), "klei");
}
