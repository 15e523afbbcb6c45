// Hostile XML: external entities must never be read (XXE), entity bombs must stop at once,
// and neither the reader nor the validator may crash or leak the content anywhere.

#include "GmlTestUtil.hpp"

namespace strata::io {
namespace {
using namespace gmltest;
using test::TempDir;

constexpr const char* kSecret = "STRATA-SECRET-7f3a9c";

/// A local file whose content must never show up, and documents pointing at it.
struct XxeFiles {
    TempDir dir{"gml_xxe"};
    std::filesystem::path secret = dir / "secret.txt";
    XxeFiles() { test::writeFile(secret, std::string(kSecret) + "\n"); }
    std::filesystem::path write(const std::string& name, const std::string& doctype,
                                const std::string& body) {
        auto path = dir / name;
        test::writeFile(path, "<?xml version=\"1.0\"?>\n" + doctype + "\n" + body + "\n");
        return path;
    }
    std::string secretUri() const { return "file://" + secret.string(); }
};

void expectRefused(const std::filesystem::path& path) {
    try {
        (void)readGml(path);
        ADD_FAILURE() << "read a document with a DOCTYPE";
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()).find(kSecret), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(path.string() + ":"), std::string::npos);
    }
    const auto v = validateGml(path, schemaPaths());
    EXPECT_FALSE(v.ok());
    for (const auto& m : v.messages)
        EXPECT_EQ(m.find(kSecret), std::string::npos) << m;
}

TEST(GmlHostileInput, ExternalEntityIsNeverRead) {
    XxeFiles f;
    const std::string root =
        "<sbrt:StackCoverage xmlns:sbrt=\"http://strata.example.org/sbrt/1.0\">";
    auto general = f.write(
        "xxe.gml", "<!DOCTYPE sbrt:StackCoverage [<!ENTITY xxe SYSTEM \"" + f.secretUri() + "\">]>",
        root + "&xxe;</sbrt:StackCoverage>");
    expectRefused(general);
    auto attribute =
        f.write("xxe-attr.gml", "<!DOCTYPE x [<!ENTITY xxe SYSTEM \"" + f.secretUri() + "\">]>",
                "<x a=\"&xxe;\"/>");
    expectRefused(attribute);
    auto parameter =
        f.write("xxe-param.gml",
                "<!DOCTYPE x [<!ENTITY % p SYSTEM \"" + f.secretUri() + "\"> %p;]>", "<x/>");
    expectRefused(parameter);
    auto external = f.write("xxe-dtd.gml", "<!DOCTYPE x SYSTEM \"" + f.secretUri() + "\">", "<x/>");
    expectRefused(external);
}

TEST(GmlHostileInput, EntityWithoutDoctypeIsMalformed) {
    TempDir dir("gml_xxe");
    test::writeFile(dir / "undeclared.gml", "<?xml version=\"1.0\"?>\n<x>&xxe;</x>\n");
    expectReadError(dir / "undeclared.gml", "malformed XML");
}

TEST(GmlHostileInput, BillionLaughsStopsAtOnce) {
    TempDir dir("gml_bomb");
    std::string dtd = "<!DOCTYPE lolz [\n<!ENTITY lol \"lol\">\n";
    for (int level = 1; level <= 10; ++level) {
        dtd += "<!ENTITY lol" + std::to_string(level) + " \"";
        for (int k = 0; k < 10; ++k)
            dtd += "&lol" + (level == 1 ? std::string() : std::to_string(level - 1)) + ";";
        dtd += "\">\n";
    }
    dtd += "]>\n";
    const std::string root =
        "<sbrt:StackCoverage xmlns:sbrt=\"http://strata.example.org/sbrt/1.0\"";
    auto path = dir / "bomb.gml";
    // Expanded this would be 10^10 "lol"s (30 GB); it must be refused, not expanded. libxml2
    // reads ahead of the DOCTYPE node the reader hands out, and its entity amplification check
    // ("entity reference loop") stops the bomb there; otherwise the DOCTYPE is refused.
    test::writeFile(path,
                    "<?xml version=\"1.0\"?>\n" + dtd + root + ">&lol10;</sbrt:StackCoverage>\n");
    const std::string message = expectReadError(path, "");
    EXPECT_TRUE(message.find("DOCTYPE is not allowed") != std::string::npos ||
                message.find("entity reference loop") != std::string::npos)
        << message;
    auto attr = dir / "bomb-attr.gml";
    test::writeFile(attr, "<?xml version=\"1.0\"?>\n" + dtd + root + " a=\"&lol10;\"/>\n");
    expectReadError(attr, "malformed XML");
    EXPECT_FALSE(validateGml(attr, schemaPaths()).ok());
    const auto v = validateGml(path, schemaPaths());
    EXPECT_FALSE(v.ok());
    EXPECT_FALSE(isSbrtGml(path)) << "a DOCTYPE makes a file unreadable, so it is not SBRT-GML";
}

TEST(GmlHostileInput, HugeTextNodeIsBounded) {
    TempDir dir("gml_huge");
    // 12 MB in one text node: past libxml2's 10 MB limit without XML_PARSE_HUGE.
    std::string doc = "<?xml version=\"1.0\"?>\n<sbrt:StackCoverage xmlns:sbrt=\"http://strata."
                      "example.org/sbrt/1.0\">";
    doc += std::string(12u << 20, '7');
    doc += "</sbrt:StackCoverage>\n";
    test::writeFile(dir / "huge.gml", doc);
    expectReadError(dir / "huge.gml", "");
}

TEST(GmlHostileInput, DeepNestingIsBounded) {
    TempDir dir("gml_deep");
    std::string doc = "<?xml version=\"1.0\"?>\n<sbrt:StackCoverage xmlns:sbrt=\"http://strata."
                      "example.org/sbrt/1.0\">";
    for (int k = 0; k < 5000; ++k)
        doc += "<a>";
    for (int k = 0; k < 5000; ++k)
        doc += "</a>";
    test::writeFile(dir / "deep.gml", doc + "</sbrt:StackCoverage>\n");
    expectReadError(dir / "deep.gml", "");
}

} // namespace
} // namespace strata::io
