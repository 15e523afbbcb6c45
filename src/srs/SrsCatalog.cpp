#include "SrsCatalog_detail.hpp"

#include <map>
#include <string>

// Names, axis abbreviations and directions below are those of the EPSG dataset (as printed by
// `projinfo` / `gdalsrsinfo -o projjson`); labels follow the rule in Srs.hpp.

namespace strata::srs::detail {
namespace {

Axis axis(std::string label, std::string abbreviation, std::string unit, AxisDirection d) {
    return Axis{std::move(label), std::move(abbreviation), std::move(unit), d, std::nullopt};
}

Axis polarAxis(std::string label, AxisDirection d, double meridianDeg) {
    Axis a = axis(label, label, "m", d);
    a.meridianDeg = meridianDeg;
    return a;
}

// Functions, not globals: the tables below are built on first use, possibly during another
// translation unit's static initialisation.
Axis lat() { return axis("Lat", "Lat", "deg", AxisDirection::North); }
Axis lon() { return axis("Long", "Lon", "deg", AxisDirection::East); }
Axis ellH() { return axis("h", "h", "m", AxisDirection::Up); }
Axis easting() { return axis("E", "E", "m", AxisDirection::East); }
Axis northing() { return axis("N", "N", "m", AxisDirection::North); }
// RD New, Lambert 72, Lambert-93, Pseudo-Mercator abbreviate easting/northing as X/Y.
Axis gridX() { return axis("X", "X", "m", AxisDirection::East); }
Axis gridY() { return axis("Y", "Y", "m", AxisDirection::North); }
Axis gravityH() { return axis("H", "H", "m", AxisDirection::Up); }

CrsEntry entry(std::string name, SrsKind kind, std::vector<Axis> axes,
               Method method = Method::None) {
    return CrsEntry{std::move(name), kind, std::move(axes), method, 0, true};
}

void addWgs84(std::map<int, CrsEntry>& t) {
    t[4326] = entry("WGS 84", SrsKind::Geographic2D, {lat(), lon()}, Method::LatLon);
    t[4979] = entry("WGS 84", SrsKind::Geographic3D, {lat(), lon(), ellH()}, Method::LatLon);
    t[4978] = entry("WGS 84", SrsKind::Geocentric,
                    {axis("X", "X", "m", AxisDirection::GeocentricX),
                     axis("Y", "Y", "m", AxisDirection::GeocentricY),
                     axis("Z", "Z", "m", AxisDirection::GeocentricZ)},
                    Method::Geocentric);
    for (int zone = 1; zone <= 60; ++zone) {
        for (bool north : {true, false}) {
            CrsEntry e = entry("WGS 84 / UTM zone " + std::to_string(zone) + (north ? "N" : "S"),
                               SrsKind::Projected, {easting(), northing()}, Method::Utm);
            e.zone = zone;
            e.north = north;
            t[(north ? 32600 : 32700) + zone] = std::move(e);
        }
    }
    // UPS grid axes point south along meridians 90 E and 180 (north) or north along 90 E and
    // 0 (south). EPSG:32661/32761 list northing first; 5041/5042 are their (E,N) twins.
    const Axis nN = polarAxis("N", AxisDirection::South, 180.0);
    const Axis nE = polarAxis("E", AxisDirection::South, 90.0);
    const Axis sN = polarAxis("N", AxisDirection::North, 0.0);
    const Axis sE = polarAxis("E", AxisDirection::North, 90.0);
    t[32661] =
        entry("WGS 84 / UPS North (N,E)", SrsKind::Projected, {nN, nE}, Method::UpsNorthingFirst);
    t[32761] =
        entry("WGS 84 / UPS South (N,E)", SrsKind::Projected, {sN, sE}, Method::UpsNorthingFirst);
    t[5041] =
        entry("WGS 84 / UPS North (E,N)", SrsKind::Projected, {nE, nN}, Method::UpsEastingFirst);
    t[5042] =
        entry("WGS 84 / UPS South (E,N)", SrsKind::Projected, {sE, sN}, Method::UpsEastingFirst);
    t[32761].north = false;
    t[5042].north = false;
}

// The Dutch national grid, converted by RdNew.cpp (its heights pass through unchanged).
void addRdNew(std::map<int, CrsEntry>& t) {
    t[28992] = entry("Amersfoort / RD New", SrsKind::Projected, {gridX(), gridY()},
                     Method::RdNew);
    t[7415] = entry("Amersfoort / RD New + NAP height", SrsKind::Compound,
                    {gridX(), gridY(), gravityH()}, Method::RdNew);
}

// ETRS89, converted as WGS 84: the two agree to about 1 m in Europe (they drift apart by
// ~2.5 cm a year since 1989), the null transformation EPSG:1149 "ETRS89 to WGS 84 (1)" that
// PROJ and GDAL apply too when no time-dependent one is asked for. GRS80 and WGS 84 differ
// by 0.1 mm in the semi-minor axis, so UTM on either ellipsoid agrees to well under 1 mm.
void addEtrs89(std::map<int, CrsEntry>& t) {
    t[4258] = entry("ETRS89", SrsKind::Geographic2D, {lat(), lon()}, Method::LatLon);
    t[4937] = entry("ETRS89", SrsKind::Geographic3D, {lat(), lon(), ellH()}, Method::LatLon);
    for (int zone = 28; zone <= 38; ++zone) {
        CrsEntry e = entry("ETRS89 / UTM zone " + std::to_string(zone) + "N",
                           SrsKind::Projected, {easting(), northing()}, Method::Utm);
        e.zone = zone;
        e.north = true;
        t[25800 + zone] = std::move(e);
    }
}

// Known but not convertible: other datums need a datum transformation (grids, Helmert
// parameters) that GeographicLib does not provide, so Strata carries them untouched.
void addCarriedOnly(std::map<int, CrsEntry>& t) {
    t[5709] = entry("NAP height", SrsKind::Vertical, {gravityH()});
    t[27700] = entry("OSGB36 / British National Grid", SrsKind::Projected, {easting(), northing()});
    // LAEA Europe lists northing first.
    t[3035] = entry("ETRS89-extended / LAEA Europe", SrsKind::Projected, {gridY(), gridX()});
    t[3857] = entry("WGS 84 / Pseudo-Mercator", SrsKind::Projected, {gridX(), gridY()});
    t[31370] = entry("BD72 / Belgian Lambert 72", SrsKind::Projected, {gridX(), gridY()});
    t[2154] = entry("RGF93 v1 / Lambert-93", SrsKind::Projected, {gridX(), gridY()});
}

const std::map<int, CrsEntry>& epsgTable() {
    static const std::map<int, CrsEntry> table = [] {
        std::map<int, CrsEntry> t;
        addWgs84(t);
        addRdNew(t);
        addEtrs89(t);
        addCarriedOnly(t);
        return t;
    }();
    return table;
}

} // namespace

const CrsEntry* findEpsg(int code) {
    const auto& t = epsgTable();
    auto it = t.find(code);
    return it == t.end() ? nullptr : &it->second;
}

const CrsEntry& crs84Entry() {
    static const CrsEntry e =
        entry("WGS 84 (CRS84)", SrsKind::Geographic2D, {lon(), lat()}, Method::LonLat);
    return e;
}

const CrsEntry& crs84hEntry() {
    static const CrsEntry e =
        entry("WGS 84 (CRS84h)", SrsKind::Geographic3D, {lon(), lat(), ellH()}, Method::LonLat);
    return e;
}

const CrsEntry& localEnuEntry() {
    static const CrsEntry e =
        entry("local east-north-up frame on WGS 84", SrsKind::Local,
              {axis("E", "E", "m", AxisDirection::East), axis("N", "N", "m", AxisDirection::North),
               axis("U", "U", "m", AxisDirection::Up)},
              Method::LocalEnu);
    return e;
}

} // namespace strata::srs::detail
