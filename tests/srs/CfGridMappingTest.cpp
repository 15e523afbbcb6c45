// The CF grid mappings written from Strata's own table: the defining parameters of each CRS
// (GDAL's reading of them is checked in tests/io/voxel/VoxelGeoreferenceTest.cpp).

#include "strata/srs/CfGridMapping.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace strata::srs;

namespace {
std::map<std::string, double> params(const CfGridMapping& m) {
    std::map<std::string, double> out;
    for (const auto& p : m.parameters)
        out[p.name] = p.values.front();
    return out;
}
} // namespace

TEST(CfGridMappingTest, utmZonesAreTransverseMercatorOnWgs84) {
    auto n = cfGridMapping(Srs::parse("EPSG:32631"));
    ASSERT_TRUE(n);
    EXPECT_EQ(n->gridMappingName, "transverse_mercator");
    auto p = params(*n);
    EXPECT_EQ(p.at("longitude_of_central_meridian"), 3.0);
    EXPECT_EQ(p.at("false_northing"), 0.0);
    EXPECT_EQ(p.at("scale_factor_at_central_meridian"), 0.9996);
    EXPECT_EQ(p.at("semi_major_axis"), 6378137.0);
    EXPECT_EQ(p.at("inverse_flattening"), 298.257223563);
    EXPECT_EQ(n->xUnits, "m");
    EXPECT_NE(n->crsWkt.find("AUTHORITY[\"EPSG\",\"32631\"]]"), std::string::npos);
    auto s = cfGridMapping(Srs::utm(60, false)); // zone 60 south: 177 E, false northing 1e7
    ASSERT_TRUE(s);
    EXPECT_EQ(params(*s).at("longitude_of_central_meridian"), 177.0);
    EXPECT_EQ(params(*s).at("false_northing"), 10000000.0);
    EXPECT_EQ(params(*cfGridMapping(Srs::utm(1, true))).at("longitude_of_central_meridian"),
              -177.0);
}

TEST(CfGridMappingTest, nationalGridsAndPolarStereographic) {
    auto rd = cfGridMapping(Srs::parse("EPSG:28992"));
    ASSERT_TRUE(rd);
    EXPECT_EQ(rd->gridMappingName, "oblique_stereographic");
    EXPECT_EQ(params(*rd).at("false_easting"), 155000.0);
    EXPECT_EQ(params(*rd).at("semi_major_axis"), 6377397.155); // Bessel 1841
    // RD New + NAP: the horizontal part.
    EXPECT_EQ(cfGridMapping(Srs::parse("EPSG:7415"))->crsWkt, rd->crsWkt);
    auto bng = cfGridMapping(Srs::parse("urn:ogc:def:crs:EPSG::27700"));
    ASSERT_TRUE(bng);
    EXPECT_EQ(params(*bng).at("false_northing"), -100000.0);
    EXPECT_EQ(params(*bng).at("longitude_of_central_meridian"), -2.0);
    auto ups = cfGridMapping(Srs::parse("EPSG:32761"));
    ASSERT_TRUE(ups);
    EXPECT_EQ(ups->gridMappingName, "polar_stereographic");
    EXPECT_EQ(params(*ups).at("latitude_of_projection_origin"), -90.0);
    EXPECT_EQ(params(*ups).at("scale_factor_at_projection_origin"), 0.994);
}

TEST(CfGridMappingTest, geographicCrssUseDegreesEastAndNorth) {
    for (auto id : {"EPSG:4326", "EPSG:4979", "OGC:CRS84", "OGC:CRS84h", "EPSG:4258"}) {
        auto m = cfGridMapping(Srs::parse(id));
        ASSERT_TRUE(m) << id;
        EXPECT_EQ(m->gridMappingName, "latitude_longitude");
        EXPECT_EQ(m->xStandardName, "longitude");
        EXPECT_EQ(m->xUnits, "degrees_east");
        EXPECT_EQ(m->yUnits, "degrees_north");
        EXPECT_EQ(m->crsWkt.rfind("GEOGCS[", 0), 0u) << id;
    }
}

TEST(CfGridMappingTest, noMappingWhereCfHasNoneOrStrataDoesNotKnowTheCrs) {
    for (auto id : {"EPSG:4978", "EPSG:5709", "ENU:52.1,4.3,0", "EPSG:2056", "EPSG:3857"})
        EXPECT_FALSE(cfGridMapping(Srs::parse(id))) << id;
}

TEST(CfGridMappingTest, lambertConicHasTwoStandardParallels) {
    auto m = cfGridMapping(Srs::parse("EPSG:2154"));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->gridMappingName, "lambert_conformal_conic");
    const CfParameter* sp = nullptr;
    for (const auto& p : m->parameters)
        if (p.name == "standard_parallel")
            sp = &p;
    ASSERT_TRUE(sp);
    EXPECT_EQ(sp->values, (std::vector<double>{49.0, 44.0}));
    EXPECT_NE(m->crsWkt.find("PARAMETER[\"standard_parallel_2\",44]"), std::string::npos);
    EXPECT_EQ(cfGridMapping(Srs::parse("EPSG:3035"))->gridMappingName,
              "lambert_azimuthal_equal_area");
}
