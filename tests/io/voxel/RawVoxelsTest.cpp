// Raw label volumes with a JSON sidecar: round trips, byte orders and every sidecar error.

#include "io/voxel/VoxelTestFiles.hpp"

#include "strata/io/voxel/RawVoxels.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

VoxelVolume sample(VoxelType t, VoxelOrder order) {
    test::LayeredSpec s;
    s.nx = 9, s.ny = 6, s.nz = 17;
    s.type = t;
    s.order = order;
    s.nodata = voxelTypeRange(t).first;
    s.palette = {1, 2, 3, voxelTypeRange(t).second};
    auto v = test::makeLayeredVolume(s);
    v.legend = {{1, {"clay", "1", Rgb{1, 2, 3}}}, {2, {"fine sand", "2", std::nullopt}}};
    return v;
}

class RawVoxelsTypes : public ::testing::TestWithParam<std::tuple<VoxelType, VoxelOrder>> {};

TEST_P(RawVoxelsTypes, RoundTripThroughSidecarOrRawPath) {
    auto [type, order] = GetParam();
    test::TempDir dir("raw_types");
    auto v = sample(type, order);
    writeRawVoxels(v, dir / "model.json");
    EXPECT_EQ(std::filesystem::file_size(dir / "model.raw"), v.data.size());
    for (auto path : {dir / "model.json", dir / "model.raw"}) {
        auto r = readRawVoxels(path);
        EXPECT_EQ(r.order, order);
        EXPECT_EQ(r.data, v.data);
        test::expectSameVoxels(v, r, 0.0);
        EXPECT_EQ(r.legend, v.legend);
        EXPECT_EQ(r.geometry.grid.srs, v.geometry.grid.srs);
    }
}

INSTANTIATE_TEST_SUITE_P(
    All, RawVoxelsTypes,
    ::testing::Combine(::testing::Values(VoxelType::Int8, VoxelType::UInt8, VoxelType::Int16,
                                         VoxelType::UInt16, VoxelType::Int32),
                       ::testing::Values(VoxelOrder::XFastest, VoxelOrder::ZFastest)),
    [](const auto& p) {
        return std::string(voxelTypeName(std::get<0>(p.param))) +
               (std::get<1>(p.param) == VoxelOrder::XFastest ? "_xfastest" : "_zfastest");
    });

TEST(RawVoxels, BigEndianLabelsAndDefaults) {
    test::TempDir dir("raw_big");
    // 2 x 1 x 2 int16 labels, x fastest: 258, -2, 1, 772 written big-endian.
    test::writeFile(dir / "b.bin", std::string("\x01\x02\xff\xfe\x00\x01\x03\x04", 8));
    test::writeFile(dir / "b.json", R"({"nx": 2, "ny": 1, "nz": 2, "dtype": "int16",
        "byte_order": "big", "data": "b.bin", "spacing": [10, 10, 0.5],
        "origin": [1000, 2000, -5]})");
    auto v = readRawVoxels(dir / "b.json");
    EXPECT_EQ(v.label(0, 0, 0), 258);
    EXPECT_EQ(v.label(1, 0, 0), -2);
    EXPECT_EQ(v.label(0, 0, 1), 1);
    EXPECT_EQ(v.label(1, 0, 1), 772);
    EXPECT_EQ(v.order, VoxelOrder::XFastest);
    EXPECT_DOUBLE_EQ(v.geometry.zBase, -5.0);
    EXPECT_DOUBLE_EQ(v.geometry.dz, 0.5);
    EXPECT_FALSE(v.nodata);
}

std::string sidecarError(const test::TempDir& dir, const std::string& json,
                         std::size_t rawBytes = 24) {
    test::writeFile(dir / "m.raw", std::string(rawBytes, '\0'));
    test::writeFile(dir / "m.json", json);
    try {
        readRawVoxels(dir / "m.json");
    } catch (const ParseError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no ParseError for " << json;
    return {};
}

TEST(RawVoxels, SidecarErrorsNameTheKey) {
    test::TempDir dir("raw_errors");
    const std::string side = (dir / "m.json").string();
    struct Case {
        std::string json, expect;
    };
    const std::string ok = R"("ny": 3, "nz": 4, "dtype": "uint8")";
    const Case cases[] = {
        {"{" + ok + "}", ": key 'nx': missing (expected a positive integer)"},
        {R"({"nx": "2", )" + ok + "}", ": key 'nx': expected a positive integer"},
        {R"({"nx": -2, )" + ok + "}", ": key 'nx': expected a positive integer"},
        {R"({"nx": 2.5, )" + ok + "}", ": key 'nx': expected a positive integer"},
        {R"({"nx": 2, "ny": 3, "nz": 4, "dtype": "float32"})", ": key 'dtype': voxel type"},
        {R"({"nx": 2, "ny": 3, "nz": 4})", ": key 'dtype': missing"},
        {R"({"nx": 2, )" + ok + R"(, "order": "y-fastest"})", ": key 'order': expected"},
        {R"({"nx": 2, )" + ok + R"(, "origin": [1, 2]})", ": key 'origin': expected an array of 3"},
        {R"({"nx": 2, )" + ok + R"(, "spacing": [1, 0, 1]})",
         ": key 'spacing': expected an array of 3 positive numbers"},
        {R"({"nx": 2, )" + ok + R"(, "nodata": 300})", ": key 'nodata': expected an integer"},
        {R"({"nx": 2, )" + ok + R"(, "byte_order": "middle"})", ": key 'byte_order': expected"},
        {R"({"nx": 2, )" + ok + R"(, "srs": 7415})", ": key 'srs': expected a string"},
        {R"({"nx": 2, )" + ok + R"(, "materials": [{"name": "clay"}]})",
         ": key 'materials[0].code': missing"},
        {R"({"nx": 2, )" + ok + R"(, "materials": [{"code": 1, "color": [1, 2, 256]}]})",
         ": key 'materials[0].color': expected [r, g, b]"},
        {R"({"nx": 2, )" + ok + R"(, "materials": [{"code": 1}, {"code": 1}]})",
         ": key 'materials[1].code': 1 appears twice"},
        {R"({"nx": 2, )" + ok + R"(, "spacnig": [1, 1, 1]})", ": unknown key 'spacnig'"},
        {R"({"nx": 2, )", ": not valid JSON"},
        {"[1, 2]", ": expected a JSON object"},
    };
    for (const auto& c : cases) {
        auto m = sidecarError(dir, c.json);
        EXPECT_EQ(m.rfind(side + c.expect, 0), 0u) << m;
    }
}

TEST(RawVoxels, RawSizeMustMatchExactly) {
    test::TempDir dir("raw_size");
    const std::string json = R"({"nx": 2, "ny": 3, "nz": 4, "dtype": "int16"})";
    auto m = sidecarError(dir, json, 47);
    EXPECT_NE(m.find("holds 47 bytes"), std::string::npos) << m;
    EXPECT_NE(m.find("(48 bytes)"), std::string::npos) << m;
    sidecarError(dir, json, 49);
    // 10^12 voxels declared, a tiny raw file: an error, not an allocation.
    m = sidecarError(dir, R"({"nx": 10000, "ny": 10000, "nz": 10000, "dtype": "int32"})");
    EXPECT_NE(m.find("4000000000000 bytes"), std::string::npos) << m;
    std::filesystem::remove(dir / "m.raw");
    EXPECT_THROW(readRawVoxels(dir / "m.json"), IoError);
    EXPECT_THROW(readRawVoxels(dir / "nothing.json"), IoError);
}

TEST(RawVoxels, SidecarTextIsStable) {
    test::TempDir dir("raw_text");
    auto v = sample(VoxelType::Int16, VoxelOrder::ZFastest);
    writeRawVoxels(v, dir / "a.json");
    auto text = test::readFile(dir / "a.json");
    EXPECT_NE(text.find("\"order\": \"z-fastest\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"data\": \"a.raw\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"nodata\": -32768"), std::string::npos) << text;
    writeRawVoxels(v, dir / "b.raw"); // a raw name: the sidecar goes beside it
    EXPECT_TRUE(std::filesystem::exists(dir / "b.json"));
    EXPECT_EQ(test::readFile(dir / "a.raw"), test::readFile(dir / "b.raw"));
}

} // namespace
} // namespace strata::io
