// CSV writers of the field types, read back with the project's RFC 4180 reader.

#include "strata/io/field/MaterialRasterWrite.hpp"
#include "strata/io/field/PointFieldWrite.hpp"
#include "strata/io/field/ScalarRasterWrite.hpp"
#include "strata/io/field/ZoneTableWrite.hpp"

#include "io/field/FieldTestData.hpp"
#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strata::io {
namespace {

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& file) {
    CsvReader reader(file, {.delimiter = ','});
    std::vector<std::vector<std::string>> rows;
    CsvRecord rec;
    while (reader.next(rec))
        rows.push_back(rec.fields);
    return rows;
}

using Row = std::vector<std::string>;

TEST(FieldCsvTest, aSliceHasOneQuotedRecordPerCell) {
    test::TempDir dir("csv");
    writeMaterialRasterCsv(test::sliceRaster(), dir / "slice.csv");
    auto rows = readCsv(dir / "slice.csv");
    ASSERT_EQ(rows.size(), 7u);
    EXPECT_EQ(rows[0], (Row{"x", "y", "z", "material_code", "material_name"}));
    EXPECT_EQ(rows[1], (Row{"155050", "463025", "-12.5", "3", "klei"}));
    EXPECT_EQ(rows[2], (Row{"155150", "463025", "-12.5", "5", "zand, \"fijn\""}));
    EXPECT_EQ(rows[3], (Row{"155250", "463025", "-12.5", "unknown", "unknown"}));
    EXPECT_EQ(rows[6], (Row{"155250", "463075", "-12.5", "3", "klei"}));
    const auto bytes = test::readFile(dir / "slice.csv");
    EXPECT_NE(bytes.find("\"zand, \"\"fijn\"\"\"\r\n"), std::string::npos); // RFC 4180 quoting
}

TEST(FieldCsvTest, aSectionGivesDistanceMapPointAndHeight) {
    test::TempDir dir("csv");
    writeMaterialRasterCsv(test::sectionRaster(), dir / "section.csv");
    auto rows = readCsv(dir / "section.csv");
    ASSERT_EQ(rows.size(), 13u);
    EXPECT_EQ(rows[0], (Row{"distance", "x", "y", "z", "material_code", "material_name"}));
    EXPECT_EQ(rows[1], (Row{"5", "1005", "2000", "-9.75", "3", "klei"}));
    EXPECT_EQ(rows[3], (Row{"25", "1020", "2005", "-9.75", "1", "veen"}));
    EXPECT_EQ(rows[4], (Row{"35", "1020", "2015", "-9.75", "1", "veen"}));
    EXPECT_EQ(rows[12], (Row{"35", "1020", "2015", "-8.75", "unknown", "unknown"}));
}

TEST(FieldCsvTest, scalarRastersPointFieldsAndZoneTables) {
    test::TempDir dir("csv");
    writeScalarRasterCsv(test::thicknessRaster(), dir / "t.csv");
    auto t = readCsv(dir / "t.csv");
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t[0], (Row{"x", "y", "value"}));
    EXPECT_EQ(t[1], (Row{"155012.5", "463012.5", "1.5"}));
    EXPECT_EQ(t[2], (Row{"155037.5", "463012.5", ""})); // NaN: no value
    EXPECT_EQ(t[3], (Row{"155012.5", "463037.5", "0.1"}));

    field::PointField normals{"EPSG:28992",          "normal", "", 3, {{1, 2, -3.5}, {4, 5, 6}},
                              {0, 0, 1, 0.6, 0.8, 0}};
    writePointFieldCsv(normals, dir / "n.csv");
    auto n = readCsv(dir / "n.csv");
    ASSERT_EQ(n.size(), 3u);
    EXPECT_EQ(n[0], (Row{"x", "y", "z", "nx", "ny", "nz"}));
    EXPECT_EQ(n[1], (Row{"1", "2", "-3.5", "0", "0", "1"}));
    EXPECT_EQ(n[2], (Row{"4", "5", "6", "0.6", "0.8", "0"}));
    field::PointField dist{"", "distance", "m", 1, {{1, 2, 3}}, {12.25}};
    writePointFieldCsv(dist, dir / "d.csv");
    EXPECT_EQ(readCsv(dir / "d.csv")[1], (Row{"1", "2", "3", "12.25"}));

    field::ZoneTable z{"zand", {{"klei", "3", 12.5, 1000, 8000}, {"veen\nlaag", "", 0, 0, 50}}};
    writeZoneTableCsv(z, dir / "z.csv");
    auto zr = readCsv(dir / "z.csv");
    ASSERT_EQ(zr.size(), 3u);
    EXPECT_EQ(zr[0], (Row{"zone", "code", "percent", "volume_m3", "zone_volume_m3"}));
    EXPECT_EQ(zr[1], (Row{"klei", "3", "12.5", "1000", "8000"}));
    EXPECT_EQ(zr[2], (Row{"veen\nlaag", "", "0", "0", "50"}));
    // An empty table is a header alone.
    writeZoneTableCsv({}, dir / "empty.csv");
    EXPECT_EQ(test::readFile(dir / "empty.csv"), "zone,code,percent,volume_m3,zone_volume_m3\r\n");
}

TEST(FieldCsvTest, inconsistentFieldsAreRefusedAndLeaveNoFile) {
    test::TempDir dir("csv");
    auto r = test::sliceRaster();
    r.values.pop_back();
    EXPECT_THROW(writeMaterialRasterCsv(r, dir / "a.csv"), ValueError);
    r = test::sliceRaster();
    r.values[0] = 9;
    EXPECT_THROW(writeMaterialRasterCsv(r, dir / "a.csv"), ValueError);
    auto s = test::thicknessRaster();
    s.values.push_back(1);
    EXPECT_THROW(writeScalarRasterCsv(s, dir / "a.csv"), ValueError);
    field::PointField two{"", "v", "", 2, {{1, 2, 3}}, {1, 2}};
    EXPECT_THROW(writePointFieldCsv(two, dir / "a.csv"), ValueError);
    field::PointField short_{"", "v", "", 1, {{1, 2, 3}}, {}};
    EXPECT_THROW(writePointFieldCsv(short_, dir / "a.csv"), ValueError);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
    EXPECT_THROW(writeZoneTableCsv({}, dir / "no" / "a.csv"), IoError);
}

} // namespace
} // namespace strata::io
