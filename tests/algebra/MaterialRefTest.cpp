#include "strata/algebra/MaterialRef.hpp"

#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::algebra;

namespace {
MaterialTable geotop() {
    MaterialTable t;
    t.add({"klei", "3", std::nullopt});
    t.add({"zand fijn", "5", std::nullopt});
    t.add({"6", "7", std::nullopt}); // a name that is another material's code
    return t;
}
} // namespace

TEST(MaterialRefTest, namesWinOverCodesAndUnknownIsZero) {
    auto t = geotop();
    EXPECT_EQ(resolveMaterial(t, "klei"), 1);
    EXPECT_EQ(resolveMaterial(t, "5"), 2);
    EXPECT_EQ(resolveMaterial(t, "7"), 3);
    EXPECT_EQ(resolveMaterial(t, "6"), 3);
    EXPECT_EQ(resolveMaterial(t, "unknown"), kUnknownMaterial);
}

TEST(MaterialRefTest, anUnknownNameSuggestsTheNearest) {
    auto t = geotop();
    try {
        resolveMaterial(t, "zand fjn");
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean \"zand fijn\""), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(resolveMaterial(t, "granite"), ValueError);
}

TEST(MaterialRefTest, aNewNameBecomesANewMaterial) {
    auto t = geotop();
    auto id = findOrAddMaterial(t, "sand");
    EXPECT_EQ(id, 4);
    EXPECT_EQ(findOrAddMaterial(t, "sand"), 4);
    EXPECT_EQ(findOrAddMaterial(t, "klei"), 1);
}
