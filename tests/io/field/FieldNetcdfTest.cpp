// NetCDF writers of the field types, read back with the netCDF C API and with ncdump.

#include "strata/io/field/MaterialRasterWrite.hpp"
#include "strata/io/field/PointFieldWrite.hpp"
#include "strata/io/field/ScalarRasterWrite.hpp"

#include "io/field/FieldTestData.hpp"
#include "strata/util/Error.hpp"
#include "support/RunCommand.hpp"
#include "support/TempDir.hpp"

#include <netcdf.h>

#include <gtest/gtest.h>

#include <cmath>

namespace strata::io {
namespace {

/// A file open for reading, closed at scope end.
struct Nc {
    int id = -1;
    explicit Nc(const std::filesystem::path& p) {
        EXPECT_EQ(nc_open(p.c_str(), NC_NOWRITE, &id), NC_NOERR) << p;
    }
    ~Nc() { nc_close(id); }
    int var(const char* name) const {
        int v = -1;
        EXPECT_EQ(nc_inq_varid(id, name, &v), NC_NOERR) << name;
        return v;
    }
    std::vector<double> doubles(const char* name, std::size_t n) const {
        std::vector<double> out(n);
        EXPECT_EQ(nc_get_var_double(id, var(name), out.data()), NC_NOERR) << name;
        return out;
    }
    std::string text(int v, const char* att) const {
        std::size_t len = 0;
        if (nc_inq_attlen(id, v, att, &len) != NC_NOERR)
            return "<missing>";
        std::string s(len, '\0');
        nc_get_att_text(id, v, att, s.data());
        return s;
    }
    std::vector<int> dims(const char* name) const {
        int n = 0;
        nc_inq_varndims(id, var(name), &n);
        std::vector<int> d(std::size_t(n), 0);
        nc_inq_vardimid(id, var(name), d.data());
        std::vector<int> lengths;
        for (int dim : d) {
            std::size_t len = 0;
            nc_inq_dimlen(id, dim, &len);
            lengths.push_back(int(len));
        }
        return lengths;
    }
};

std::string ncdumpHeader(const std::filesystem::path& p) {
    auto r = test::runCommand("ncdump -hs " + test::shellQuote(p.string()));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return r.out;
}

TEST(FieldNetcdfTest, aSliceIsACfCategoricalGrid) {
    test::TempDir dir("nc");
    const auto r = test::sliceRaster();
    writeMaterialRasterNetcdf(r, dir / "slice.nc");
    Nc nc(dir / "slice.nc");
    EXPECT_EQ(nc.dims("material"), (std::vector<int>{2, 3}));
    std::vector<unsigned short> m(6);
    ASSERT_EQ(nc_get_var_ushort(nc.id, nc.var("material"), m.data()), NC_NOERR);
    EXPECT_EQ(m, (std::vector<unsigned short>(r.values.begin(), r.values.end())));
    EXPECT_EQ(nc.doubles("x", 3), (std::vector<double>{155050, 155150, 155250}));
    EXPECT_EQ(nc.doubles("y", 2), (std::vector<double>{463025, 463075}));
    EXPECT_EQ(nc.doubles("height", 1)[0], -12.5);
    EXPECT_EQ(nc.text(nc.var("material"), "flag_meanings"), "unknown klei zand___fijn_");
    EXPECT_EQ(nc.text(nc.var("material"), "grid_mapping"), "crs");
    EXPECT_EQ(nc.text(nc.var("crs"), "grid_mapping_name"), "oblique_stereographic");
    EXPECT_EQ(nc.text(NC_GLOBAL, "Conventions"), "CF-1.8");
    // Names as fixed-length char arrays (HDF5 1.10 crashes on damaged variable-length strings).
    EXPECT_EQ(nc.dims("material_name").size(), 2u);
    std::string names(3 * 12, '\0');
    ASSERT_EQ(nc_get_var_text(nc.id, nc.var("material_name"), names.data()), NC_NOERR);
    EXPECT_EQ(names.substr(24, 12), std::string("zand, \"fijn\"", 12));
    const auto header = ncdumpHeader(dir / "slice.nc");
    EXPECT_NE(header.find("char material_name(material_table, material_name_strlen)"),
              std::string::npos) << header;
    for (const char* var : {"x", "y", "material", "material_id", "material_name"})
        EXPECT_NE(header.find(std::string(var) + ":_Fletcher32 = \"true\""), std::string::npos)
            << var << " has no checksum\n" << header;
    EXPECT_NE(header.find("ushort material(y, x)"), std::string::npos) << header;
    EXPECT_NE(header.find("material:flag_values = 0US, 1US, 2US"), std::string::npos) << header;
}

TEST(FieldNetcdfTest, aSectionCarriesItsPathAndColumnPoints) {
    test::TempDir dir("nc");
    const auto r = test::sectionRaster();
    writeMaterialRasterNetcdf(r, dir / "section.nc");
    Nc nc(dir / "section.nc");
    EXPECT_EQ(nc.dims("material"), (std::vector<int>{3, 4}));
    EXPECT_EQ(nc.doubles("distance", 4), (std::vector<double>{5, 15, 25, 35}));
    EXPECT_EQ(nc.doubles("z", 3), (std::vector<double>{-9.75, -9.25, -8.75}));
    EXPECT_EQ(nc.doubles("column_x", 4), (std::vector<double>{1005, 1015, 1020, 1020}));
    EXPECT_EQ(nc.doubles("column_y", 4), (std::vector<double>{2000, 2000, 2005, 2015}));
    EXPECT_EQ(nc.doubles("path_y", 3), (std::vector<double>{2000, 2000, 2020}));
    EXPECT_EQ(nc.text(nc.var("material"), "coordinates"), "column_x column_y");
    EXPECT_EQ(nc.text(nc.var("z"), "positive"), "up");
    const auto header = ncdumpHeader(dir / "section.nc");
    EXPECT_NE(header.find("ushort material(z, distance)"), std::string::npos) << header;
}

TEST(FieldNetcdfTest, aScalarMapHasNaNFillAndItsName) {
    test::TempDir dir("nc");
    const auto r = test::thicknessRaster();
    writeScalarRasterNetcdf(r, dir / "t.nc");
    writeScalarRasterNetcdf(r, dir / "t2.nc");
    EXPECT_EQ(test::readFile(dir / "t.nc"), test::readFile(dir / "t2.nc"));
    Nc nc(dir / "t.nc");
    auto v = nc.doubles("klei_thickness", 4);
    EXPECT_EQ(v[0], 1.5);
    EXPECT_TRUE(std::isnan(v[1]));
    EXPECT_EQ(v[3], 3.25);
    EXPECT_EQ(nc.text(nc.var("klei_thickness"), "units"), "m");
    EXPECT_EQ(nc.text(nc.var("klei_thickness"), "long_name"), "klei thickness");
    const auto header = ncdumpHeader(dir / "t.nc");
    EXPECT_NE(header.find("double klei_thickness(y, x)"), std::string::npos) << header;
    EXPECT_NE(header.find("klei_thickness:_FillValue = NaN"), std::string::npos) << header;
    // A raster named like a coordinate still gets its own variable.
    auto odd = r;
    odd.name = "x";
    writeScalarRasterNetcdf(odd, dir / "odd.nc");
    Nc o(dir / "odd.nc");
    EXPECT_EQ(o.doubles("x_value", 4)[3], 3.25);
}

TEST(FieldNetcdfTest, pointFieldsAreCfPointFeatures) {
    test::TempDir dir("nc");
    field::PointField normals{"EPSG:28992",          "normal", "1", 3, {{1, 2, -3.5}, {4, 5, 6}},
                              {0, 0, 1, 0.6, 0.8, 0}};
    writePointFieldNetcdf(normals, dir / "n.nc");
    Nc nc(dir / "n.nc");
    EXPECT_EQ(nc.text(NC_GLOBAL, "featureType"), "point");
    EXPECT_EQ(nc.doubles("z", 2), (std::vector<double>{-3.5, 6}));
    EXPECT_EQ(nc.doubles("normal_y", 2), (std::vector<double>{0, 0.8}));
    EXPECT_EQ(nc.text(nc.var("normal_z"), "coordinates"), "x y z");
    const auto header = ncdumpHeader(dir / "n.nc");
    EXPECT_NE(header.find("double normal_x(obs)"), std::string::npos) << header;
    field::PointField dist{"", "", "m", 1, {{1, 2, 3}}, {12.25}};
    writePointFieldNetcdf(dist, dir / "d.nc");
    Nc d(dir / "d.nc");
    EXPECT_EQ(d.doubles("value", 1)[0], 12.25);
    int crs = -1;
    EXPECT_NE(nc_inq_varid(d.id, "crs", &crs), NC_NOERR); // no SRS, no grid mapping
}

TEST(FieldNetcdfTest, emptyOrInconsistentFieldsAreRefused) {
    test::TempDir dir("nc");
    EXPECT_THROW(writeScalarRasterNetcdf({}, dir / "a.nc"), ValueError);
    EXPECT_THROW(writeMaterialRasterNetcdf({}, dir / "a.nc"), ValueError);
    auto s = test::sectionRaster();
    s.path.clear();
    EXPECT_THROW(writeMaterialRasterNetcdf(s, dir / "a.nc"), ValueError);
    EXPECT_THROW(writePointFieldNetcdf({}, dir / "a.nc"), ValueError);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

} // namespace
} // namespace strata::io
