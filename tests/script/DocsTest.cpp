// docs/calc.md documents every registered function with its exact signature, and the help
// text lists every one.

#include "strata/script/Functions.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

using namespace strata;

TEST(ScriptDocsTest, calcMdDocumentsEveryFunctionWithItsSignature) {
    const std::string docs = test::readFile(std::string(STRATA_SOURCE_DIR) + "/docs/calc.md");
    const auto& registry = script::standardFunctions();
    if (const char* out = std::getenv("STRATA_WRITE_FUNCTION_REFERENCE")) // regenerate the docs
        std::ofstream(out) << script::functionReference(registry);
    for (const auto& f : registry.functions()) {
        EXPECT_NE(docs.find("#### " + f.name + "\n"), std::string::npos) << f.name;
        EXPECT_NE(docs.find("`" + script::signature(f) + "`"), std::string::npos)
            << script::signature(f);
        EXPECT_NE(docs.find(f.example), std::string::npos) << f.example;
    }
}

TEST(ScriptDocsTest, helpListsEveryFunctionWithSummaryAndExample) {
    const auto& registry = script::standardFunctions();
    const std::string help = script::functionHelp(registry);
    for (const auto& f : registry.functions()) {
        EXPECT_NE(help.find("  " + script::signature(f) + "\n"), std::string::npos) << f.name;
        EXPECT_NE(help.find("e.g. " + f.example + "\n"), std::string::npos) << f.name;
        EXPECT_FALSE(f.summary.empty());
        for (const auto& p : f.params)
            EXPECT_FALSE(p.doc.empty()) << f.name << " " << p.name;
    }
}
