#include "strata/srs/CfGridMapping.hpp"

#include "SrsCatalog_detail.hpp"
#include "strata/util/Text.hpp"

namespace strata::srs {
namespace {

// An ellipsoid and the geographic CRS on it, as EPSG defines them.
struct Datum {
    const char* geogName;  // EPSG name of the geographic CRS
    const char* datumWkt;  // WKT 1 datum name (GDAL's spelling)
    const char* ellipsoid; // EPSG ellipsoid name
    double semiMajorM;     // metres
    double inverseFlattening;
    int ellipsoidCode, datumCode, geogCode; // EPSG codes
};

constexpr Datum kWgs84{"WGS 84", "WGS_1984", "WGS 84", 6378137.0, 298.257223563, 7030, 6326, 4326};
constexpr Datum kEtrs89{"ETRS89",      "European_Terrestrial_Reference_System_1989",
                        "GRS 1980",    6378137.0,
                        298.257222101, 7019,
                        6258,          4258};
constexpr Datum kOsgb36{"OSGB36",    "OSGB_1936", "Airy 1830", 6377563.396,
                        299.3249646, 7001,        6277,        4277};
constexpr Datum kAmersfoort{"Amersfoort", "Amersfoort", "Bessel 1841", 6377397.155,
                            299.1528128,  7004,         6289,          4289};
constexpr Datum kBd72{
    "BD72", "Reseau_National_Belge_1972", "International 1924", 6378388.0, 297.0, 7022, 6313, 4313};
constexpr Datum kRgf93{"RGF93 v1",    "Reseau_Geodesique_Francais_1993_v1",
                       "GRS 1980",    6378137.0,
                       298.257222101, 7019,
                       6171,          4171};

// A projection parameter: its CF and WKT 1 names and value; a CF attribute listed twice in a
// row (standard_parallel) becomes one attribute of two values.
struct Param {
    const char* cf;
    const char* wkt;
    double value;
};

std::string authority(int code) { return "AUTHORITY[\"EPSG\",\"" + std::to_string(code) + "\"]"; }

std::string geogcsWkt(const Datum& d) {
    return "GEOGCS[\"" + std::string(d.geogName) + "\",DATUM[\"" + d.datumWkt + "\",SPHEROID[\"" +
           d.ellipsoid + "\"," + shortestDecimal(d.semiMajorM) + "," +
           shortestDecimal(d.inverseFlattening) + "," + authority(d.ellipsoidCode) + "]," +
           authority(d.datumCode) +
           "],PRIMEM[\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\","
           "0.0174532925199433,AUTHORITY[\"EPSG\",\"9122\"]]," +
           authority(d.geogCode) + "]";
}

void addEllipsoid(CfGridMapping& m, const Datum& d) {
    m.parameters.push_back({"semi_major_axis", {d.semiMajorM}});
    m.parameters.push_back({"inverse_flattening", {d.inverseFlattening}});
    m.parameters.push_back({"longitude_of_prime_meridian", {0.0}});
}

CfGridMapping geographic(const Datum& d) {
    CfGridMapping m{"latitude_longitude", {}, geogcsWkt(d), "longitude", "latitude", "degrees_east",
                    "degrees_north"};
    addEllipsoid(m, d);
    return m;
}

CfGridMapping projected(const std::string& name, int code, const Datum& d, const char* cfName,
                        const char* wktProjection, std::initializer_list<Param> params) {
    CfGridMapping m{cfName, {}, {}, "projection_x_coordinate", "projection_y_coordinate", "m", "m"};
    std::string wkt =
        "PROJCS[\"" + name + "\"," + geogcsWkt(d) + ",PROJECTION[\"" + wktProjection + "\"]";
    for (const auto& p : params) {
        if (!m.parameters.empty() && m.parameters.back().name == p.cf)
            m.parameters.back().values.push_back(p.value);
        else
            m.parameters.push_back({p.cf, {p.value}});
        wkt += ",PARAMETER[\"" + std::string(p.wkt) + "\"," + shortestDecimal(p.value) + "]";
    }
    addEllipsoid(m, d);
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
                     {{"latitude_of_projection_origin", "latitude_of_origin", 52.156160555555555},
                      {"longitude_of_projection_origin", "central_meridian", 5.387638888888889},
                      {"scale_factor_at_projection_origin", "scale_factor", 0.9999079},
                      {"false_easting", "false_easting", 155000.0},
                      {"false_northing", "false_northing", 463000.0}});
}
CfGridMapping lambertConic(const std::string& name, int code, const Datum& d, double sp1,
                           double sp2, double lat0, double lon0, double fe, double fn) {
    return projected(name, code, d, "lambert_conformal_conic", "Lambert_Conformal_Conic_2SP",
                     {{"standard_parallel", "standard_parallel_1", sp1},
                      {"standard_parallel", "standard_parallel_2", sp2},
                      {"latitude_of_projection_origin", "latitude_of_origin", lat0},
                      {"longitude_of_central_meridian", "central_meridian", lon0},
                      {"false_easting", "false_easting", fe},
                      {"false_northing", "false_northing", fn}});
}
// The WKT 1 AXIS elements of the CRS's horizontal axes in EPSG order (LAEA Europe and UPS
// list northing first; a reader matching the EPSG definition needs them; how x and y are
// stored in the file is the CF convention's business, not the WKT's).
std::string axesWkt(const Srs& srs) {
    std::string out;
    for (const auto& a : srs.axes()) {
        const char* dir = a.direction == AxisDirection::North   ? "NORTH"
                          : a.direction == AxisDirection::East  ? "EAST"
                          : a.direction == AxisDirection::South ? "SOUTH"
                                                                : nullptr;
        if (!dir)
            continue; // a height
        const auto& ab = a.abbreviation;
        const char* name = ab == "Lat"                ? "Latitude"
                           : ab == "Lon"              ? "Longitude"
                           : (ab == "E" || ab == "X") ? "Easting"
                                                      : "Northing";
        out += ",AXIS[\"" + std::string(name) + "\"," + dir + "]";
    }
    return out;
}

// Inserts the axes before the CRS's own (last) AUTHORITY.
std::optional<CfGridMapping> withAxes(std::optional<CfGridMapping> m, const Srs& srs) {
    if (m) {
        auto at = m->crsWkt.rfind(",AUTHORITY[");
        m->crsWkt.insert(at, axesWkt(srs));
    }
    return m;
}

// The mapping of `srs` with its WKT still without axes.
std::optional<CfGridMapping> mappingOf(const Srs& srs) {
    const auto* entry = detail::SrsAccess::entry(srs);
    if (!entry)
        return std::nullopt;
    auto code = srs.epsgCode().value_or(0);
    // ETRS89 converts as WGS 84 (SrsCatalog.cpp) but is written as itself.
    if (code == 4258 || code == 4937)
        return geographic(kEtrs89);
    if (code >= 25828 && code <= 25838)
        return transverseMercator(entry->name, code, kEtrs89, 0.0, -183.0 + 6.0 * (code - 25800),
                                  0.9996, 500000.0, 0.0);
    switch (entry->method) {
    case detail::Method::LatLon:
        return geographic(kWgs84);
    case detail::Method::LonLat: { // OGC:CRS84(h): WGS 84 in longitude, latitude order
        auto m = geographic(kWgs84);
        m.crsWkt = "GEOGCS[\"WGS 84 (CRS84)\"" + m.crsWkt.substr(m.crsWkt.find(',')); // the name
        m.crsWkt.replace(m.crsWkt.rfind(",AUTHORITY["), std::string::npos,
                         ",AUTHORITY[\"OGC\",\"CRS84\"]]");
        return m;
    }
    case detail::Method::Utm:
        return transverseMercator(entry->name, code, kWgs84, 0.0, -183.0 + 6.0 * entry->zone,
                                  0.9996, 500000.0, entry->north ? 0.0 : 10000000.0);
    case detail::Method::UpsNorthingFirst:
    case detail::Method::UpsEastingFirst:
        return universalPolarStereographic(entry->name, code, entry->north);
    case detail::Method::Geocentric:
    case detail::Method::LocalEnu:
        return std::nullopt;
    case detail::Method::RdNew:
        return rdNew();
    case detail::Method::None:
        break;
    }
    if (code == 27700)
        return transverseMercator(entry->name, code, kOsgb36, 49.0, -2.0, 0.9996012717, 400000.0,
                                  -100000.0);
    if (code == 3035) // LAEA Europe: EPSG lists northing first; x is the easting here
        return projected(entry->name, code, kEtrs89, "lambert_azimuthal_equal_area",
                         "Lambert_Azimuthal_Equal_Area",
                         {{"latitude_of_projection_origin", "latitude_of_center", 52.0},
                          {"longitude_of_projection_origin", "longitude_of_center", 10.0},
                          {"false_easting", "false_easting", 4321000.0},
                          {"false_northing", "false_northing", 3210000.0}});
    if (code == 31370)
        return lambertConic(entry->name, code, kBd72, 51.16666723333333, 49.8333339, 90.0,
                            4.367486666666666, 150000.013, 5400088.438);
    if (code == 2154)
        return lambertConic(entry->name, code, kRgf93, 49.0, 44.0, 46.5, 3.0, 700000.0, 6600000.0);
    return std::nullopt;
}

} // namespace

std::optional<CfGridMapping> cfGridMapping(const Srs& srs) { return withAxes(mappingOf(srs), srs); }

} // namespace strata::srs
