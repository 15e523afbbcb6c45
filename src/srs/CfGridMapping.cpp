#include "strata/srs/CfGridMapping.hpp"

#include "SrsCatalog_detail.hpp"
#include "strata/util/Text.hpp"


namespace strata::srs {
namespace {

// An ellipsoid and the geographic CRS on it, as EPSG defines them.
struct Datum {
    const char* geogName;   // EPSG name of the geographic CRS
    const char* datumWkt;   // WKT 1 datum name (GDAL's spelling)
    const char* ellipsoid;  // EPSG ellipsoid name
    double semiMajorM;      // metres
    double inverseFlattening;
    int ellipsoidCode, datumCode, geogCode; // EPSG codes
};

constexpr Datum kWgs84{"WGS 84", "WGS_1984", "WGS 84", 6378137.0, 298.257223563, 7030, 6326, 4326};
constexpr Datum kEtrs89{"ETRS89", "European_Terrestrial_Reference_System_1989", "GRS 1980",
                        6378137.0, 298.257222101, 7019, 6258, 4258};
constexpr Datum kOsgb36{"OSGB36", "OSGB_1936", "Airy 1830", 6377563.396, 299.3249646, 7001,
                        6277, 4277};
constexpr Datum kAmersfoort{"Amersfoort", "Amersfoort", "Bessel 1841", 6377397.155, 299.1528128,
                            7004, 6289, 4289};

// A projection: its CF and WKT 1 names and parameters (CF name, WKT 1 name, value).
struct Param {
    const char* cf;
    const char* wkt;
    double value;
};

std::string authority(int code) {
    return "AUTHORITY[\"EPSG\",\"" + std::to_string(code) + "\"]";
}

std::string geogcsWkt(const Datum& d) {
    return "GEOGCS[\"" + std::string(d.geogName) + "\",DATUM[\"" + d.datumWkt + "\",SPHEROID[\"" +
           d.ellipsoid + "\"," + shortestDecimal(d.semiMajorM) + "," + shortestDecimal(d.inverseFlattening) + "," +
           authority(d.ellipsoidCode) + "]," + authority(d.datumCode) +
           "],PRIMEM[\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\","
           "0.0174532925199433,AUTHORITY[\"EPSG\",\"9122\"]]," +
           authority(d.geogCode) + "]";
}

void addEllipsoid(CfGridMapping& m, const Datum& d) {
    m.parameters.push_back({"semi_major_axis", d.semiMajorM});
    m.parameters.push_back({"inverse_flattening", d.inverseFlattening});
    m.parameters.push_back({"longitude_of_prime_meridian", 0.0});
}

CfGridMapping geographic(const Datum& d) {
    CfGridMapping m{"latitude_longitude", {}, geogcsWkt(d), "longitude", "latitude",
                    "degrees_east", "degrees_north"};
    addEllipsoid(m, d);
    return m;
}

CfGridMapping projected(const std::string& name, int code, const Datum& d, const char* cfName,
                        const char* wktProjection, std::initializer_list<Param> params) {
    CfGridMapping m{cfName, {}, {}, "projection_x_coordinate", "projection_y_coordinate", "m",
                    "m"};
    std::string wkt = "PROJCS[\"" + name + "\"," + geogcsWkt(d) + ",PROJECTION[\"" +
                      wktProjection + "\"]";
    for (const auto& p : params) {
        m.parameters.push_back({p.cf, p.value});
        wkt += ",PARAMETER[\"" + std::string(p.wkt) + "\"," + shortestDecimal(p.value) + "]";
    }
    addEllipsoid(m, d);
    // No AXIS: WKT 1's default (easting, northing) is how x and y are stored, whatever the
    // axis order of the EPSG definition (UPS lists northing first).
    m.crsWkt = wkt + ",UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]]," + authority(code) + "]";
    return m;
}

CfGridMapping transverseMercator(const std::string& name, int code, const Datum& d, double lat0,
                                 double lon0, double k0, double fe, double fn) {
    return projected(name, code, d, "transverse_mercator", "Transverse_Mercator",
                     {{"latitude_of_projection_origin", "latitude_of_origin", lat0},
                      {"longitude_of_central_meridian", "central_meridian", lon0},
                      {"scale_factor_at_central_meridian", "scale_factor", k0},
                      {"false_easting", "false_easting", fe},
                      {"false_northing", "false_northing", fn}});
}

CfGridMapping universalPolarStereographic(const std::string& name, int code, bool north) {
    return projected(name, code, kWgs84, "polar_stereographic", "Polar_Stereographic",
                     {{"latitude_of_projection_origin", "latitude_of_origin", north ? 90.0 : -90.0},
                      {"straight_vertical_longitude_from_pole", "central_meridian", 0.0},
                      {"scale_factor_at_projection_origin", "scale_factor", 0.994},
                      {"false_easting", "false_easting", 2000000.0},
                      {"false_northing", "false_northing", 2000000.0}});
}

CfGridMapping rdNew() {
    // EPSG:28992: Oblique Stereographic at 52 09 22.178 N, 5 23 15.500 E.
    return projected("Amersfoort / RD New", 28992, kAmersfoort, "oblique_stereographic",
                     "Oblique_Stereographic",
                     {{"latitude_of_projection_origin", "latitude_of_origin",
                       52.156160555555555},
                      {"longitude_of_projection_origin", "central_meridian", 5.387638888888889},
                      {"scale_factor_at_projection_origin", "scale_factor", 0.9999079},
                      {"false_easting", "false_easting", 155000.0},
                      {"false_northing", "false_northing", 463000.0}});
}
} // namespace

std::optional<CfGridMapping> cfGridMapping(const Srs& srs) {
    const auto* entry = detail::SrsAccess::entry(srs);
    if (!entry)
        return std::nullopt;
    auto code = srs.epsgCode().value_or(0);
    switch (entry->method) {
    case detail::Method::LatLon:
    case detail::Method::LonLat:
        return geographic(kWgs84);
    case detail::Method::Utm:
        return transverseMercator(entry->name, code, kWgs84, 0.0, -183.0 + 6.0 * entry->zone,
                                  0.9996, 500000.0, entry->north ? 0.0 : 10000000.0);
    case detail::Method::UpsNorthingFirst:
    case detail::Method::UpsEastingFirst:
        return universalPolarStereographic(entry->name, code, entry->north);
    case detail::Method::Geocentric:
    case detail::Method::LocalEnu:
        return std::nullopt;
    case detail::Method::None:
        break;
    }
    if (code == 28992 || code == 7415)
        return rdNew();
    if (code == 27700)
        return transverseMercator(entry->name, code, kOsgb36, 49.0, -2.0, 0.9996012717, 400000.0,
                                  -100000.0);
    if (code == 4258 || code == 4937)
        return geographic(kEtrs89);
    if (code >= 25828 && code <= 25838)
        return transverseMercator(entry->name, code, kEtrs89, 0.0, -183.0 + 6.0 * (code - 25800),
                                  0.9996, 500000.0, 0.0);
    return std::nullopt;
}

} // namespace strata::srs
