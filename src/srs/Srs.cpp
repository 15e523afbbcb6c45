#include "strata/srs/Srs.hpp"

#include "Format_detail.hpp"
#include "SrsCatalog_detail.hpp"
#include "strata/util/Error.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <charconv>
#include <cmath>
#include <vector>

namespace strata::srs {
namespace {

// Authority::Ogc codes; OGC codes are names, so Srs stores them as these small numbers.
constexpr int kOgcCrs84 = 84;
constexpr int kOgcCrs84h = 85;

constexpr std::string_view kAcceptedForms =
    "accepted forms: EPSG:<code> (e.g. EPSG:4326), urn:ogc:def:crs:EPSG::<code>, "
    "http(s)://www.opengis.net/def/crs/EPSG/0/<code>, OGC:CRS84, "
    "urn:ogc:def:crs:OGC:1.3:CRS84, http://www.opengis.net/def/crs/OGC/1.3/CRS84 (also CRS84h), "
    "ENU:<lat>,<lon>[,<h>] (degrees, degrees, metres)";

char lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }

bool equalsNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (lower(a[i]) != lower(b[i])) {
            return false;
        }
    }
    return true;
}

bool consumePrefixNoCase(std::string_view& s, std::string_view prefix) {
    if (s.size() < prefix.size() || !equalsNoCase(s.substr(0, prefix.size()), prefix)) {
        return false;
    }
    s.remove_prefix(prefix.size());
    return true;
}

std::string_view trim(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && blank(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && blank(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
        std::size_t end = s.find(sep, start);
        parts.push_back(s.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) {
            return parts;
        }
        start = end + 1;
    }
}

// Quotes user text for a message, cut short so a pasted file cannot flood the terminal.
std::string quoted(std::string_view text) {
    constexpr std::size_t kMax = 80;
    return "'" + std::string(text.substr(0, kMax)) + (text.size() > kMax ? "...'" : "'");
}

[[noreturn]] void malformed(std::string_view text, const std::string& why) {
    throw ValueError("SRS identifier " + quoted(text) + " is malformed: " + why + "; " +
                     std::string(kAcceptedForms));
}

// A version field of a URN or URI: empty (URN only) or digits and dots, e.g. "0", "9.9.1".
bool isVersion(std::string_view v) {
    return v.find_first_not_of("0123456789.") == std::string_view::npos;
}

// Why `f` is not a usable local frame origin, or empty if it is.
std::string frameProblem(const LocalFrame& f) {
    using detail::formatNumber;
    if (!(f.latDeg >= -90.0 && f.latDeg <= 90.0)) {
        return "origin latitude " + formatNumber(f.latDeg) + " deg not in [-90, 90] deg";
    }
    if (!(f.lonDeg >= -180.0 && f.lonDeg <= 180.0)) {
        return "origin longitude " + formatNumber(f.lonDeg) + " deg not in [-180, 180] deg";
    }
    if (!std::isfinite(f.heightM)) {
        return "origin height " + formatNumber(f.heightM) + " m is not finite";
    }
    return {};
}

double parseNumber(std::string_view whole, std::string_view field, const char* what) {
    field = trim(field);
    if (!field.empty() && field.front() == '+') {
        field.remove_prefix(1); // from_chars rejects a leading plus sign; users write it
    }
    double v = 0.0;
    auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc{} || end != field.data() + field.size()) {
        malformed(whole, std::string(what) + " " + quoted(field) + " is not a number");
    }
    return v;
}

LocalFrame parseFrame(std::string_view whole, std::string_view fields) {
    auto parts = split(fields, ',');
    if (parts.size() != 2 && parts.size() != 3) {
        malformed(whole, "a local frame needs 2 or 3 comma-separated numbers, got " +
                             std::to_string(parts.size()));
    }
    LocalFrame f;
    f.latDeg = parseNumber(whole, parts[0], "origin latitude");
    f.lonDeg = parseNumber(whole, parts[1], "origin longitude");
    f.heightM = parts.size() == 3 ? parseNumber(whole, parts[2], "origin height") : 0.0;
    if (auto problem = frameProblem(f); !problem.empty()) {
        malformed(whole, problem);
    }
    return f;
}

Srs fromAuthority(std::string_view whole, std::string_view authority, std::string_view code) {
    if (authority.empty() || code.empty()) {
        malformed(whole, "authority and code must both be given");
    }
    if (equalsNoCase(authority, "EPSG")) {
        int n = 0;
        auto [end, ec] = std::from_chars(code.data(), code.data() + code.size(), n);
        bool digitsOnly = !code.empty() && code.find_first_not_of("0123456789") == code.npos;
        if (!digitsOnly || ec != std::errc{} || end != code.data() + code.size() || n <= 0) {
            malformed(whole, "EPSG code " + quoted(code) + " is not a positive integer");
        }
        return Srs::epsg(n);
    }
    if (equalsNoCase(authority, "OGC")) {
        if (equalsNoCase(code, "CRS84")) {
            return Srs::crs84();
        }
        if (equalsNoCase(code, "CRS84h")) {
            return Srs::crs84h();
        }
        throw UnsupportedError("SRS identifier " + quoted(whole) + ": OGC code " + quoted(code) +
                               " is not supported; Strata knows OGC:CRS84 and OGC:CRS84h");
    }
    throw UnsupportedError("SRS identifier " + quoted(whole) + ": authority " + quoted(authority) +
                           " is not supported; Strata reads EPSG and OGC identifiers and local "
                           "ENU frames; " +
                           std::string(kAcceptedForms));
}

// urn:ogc:def:crs:AUTH:VERSION:CODE (VERSION may be empty), or the legacy AUTH:CODE tail.
Srs parseUrn(std::string_view whole, std::string_view rest) {
    auto parts = split(rest, ':');
    if (parts.size() == 2) {
        return fromAuthority(whole, parts[0], parts[1]);
    }
    if (parts.size() != 3 || !isVersion(parts[1])) {
        malformed(whole, "an OGC URN is urn:ogc:def:crs:<authority>:<version>:<code>");
    }
    return fromAuthority(whole, parts[0], parts[2]);
}

// www.opengis.net/def/crs/AUTH/VERSION/CODE after the scheme.
Srs parseHttp(std::string_view whole, std::string_view rest) {
    if (!consumePrefixNoCase(rest, "www.opengis.net/def/crs/")) {
        malformed(whole, "an http(s) SRS URI must start with http://www.opengis.net/def/crs/");
    }
    auto parts = split(rest, '/');
    if (parts.size() != 3 || parts[1].empty() || !isVersion(parts[1])) {
        malformed(whole,
                  "an OGC URI is http://www.opengis.net/def/crs/<authority>/<version>/<code>");
    }
    return fromAuthority(whole, parts[0], parts[2]);
}

} // namespace

Srs::Srs(Authority authority, int code, LocalFrame frame)
    : m_authority(authority), m_code(code), m_frame(frame) {
    switch (authority) {
    case Authority::Epsg:
        m_entry = detail::findEpsg(code);
        break;
    case Authority::Ogc:
        m_entry = code == kOgcCrs84 ? &detail::crs84Entry() : &detail::crs84hEntry();
        break;
    case Authority::Local:
        m_entry = &detail::localEnuEntry();
        break;
    }
}

Srs Srs::parse(std::string_view text) {
    std::string_view s = trim(text);
    if (s.empty()) {
        malformed(text, "it is empty");
    }
    std::string_view rest = s;
    if (consumePrefixNoCase(rest, "urn:ogc:def:crs:") ||
        consumePrefixNoCase(rest, "urn:x-ogc:def:crs:")) {
        return parseUrn(s, rest);
    }
    if (consumePrefixNoCase(rest, "http://") || consumePrefixNoCase(rest, "https://")) {
        return parseHttp(s, rest);
    }
    if (consumePrefixNoCase(rest, "ENU:")) {
        return local(parseFrame(s, rest));
    }
    if (equalsNoCase(s, "CRS:84")) {
        return crs84(); // the WMS 1.3 spelling of CRS84
    }
    auto parts = split(s, ':');
    if (parts.size() != 2) {
        malformed(s, "expected <authority>:<code>");
    }
    return fromAuthority(s, parts[0], parts[1]);
}

Srs Srs::epsg(int code) {
    if (code <= 0) {
        throw ValueError("EPSG code " + std::to_string(code) + " is not a positive integer");
    }
    return Srs(Authority::Epsg, code, {});
}

Srs Srs::crs84() { return Srs(Authority::Ogc, kOgcCrs84, {}); }

Srs Srs::crs84h() { return Srs(Authority::Ogc, kOgcCrs84h, {}); }

Srs Srs::utm(int zone, bool north) {
    if (zone < 1 || zone > 60) {
        throw ValueError("UTM zone " + std::to_string(zone) + " not in [1, 60]");
    }
    return epsg((north ? 32600 : 32700) + zone);
}

Srs Srs::utmForPoint(double latDeg, double lonDeg) {
    using detail::formatNumber;
    if (!(latDeg >= -90.0 && latDeg <= 90.0) || !std::isfinite(lonDeg)) {
        throw ValueError("cannot pick a UTM zone for latitude " + formatNumber(latDeg) +
                         " deg, longitude " + formatNumber(lonDeg) +
                         " deg: latitude must be in [-90, 90] deg and longitude finite");
    }
    // StandardZone assumes lon in [-540, 540); reduce first so any finite longitude works.
    double lon = std::remainder(lonDeg, 360.0);
    int zone = GeographicLib::UTMUPS::StandardZone(latDeg, lon);
    bool north = latDeg >= 0.0;
    return zone == GeographicLib::UTMUPS::UPS ? epsg(north ? 32661 : 32761) : utm(zone, north);
}

Srs Srs::local(const LocalFrame& origin) {
    if (auto problem = frameProblem(origin); !problem.empty()) {
        throw ValueError("local ENU frame: " + problem);
    }
    return Srs(Authority::Local, 0, origin);
}

std::string Srs::ogcUri() const {
    switch (m_authority) {
    case Authority::Epsg:
        return "http://www.opengis.net/def/crs/EPSG/0/" + std::to_string(m_code);
    case Authority::Ogc:
        return m_code == kOgcCrs84 ? "http://www.opengis.net/def/crs/OGC/1.3/CRS84"
                                   : "http://www.opengis.net/def/crs/OGC/0/CRS84h";
    case Authority::Local:
        break;
    }
    return shortId();
}

std::string Srs::shortId() const {
    using detail::formatNumber;
    switch (m_authority) {
    case Authority::Epsg:
        return "EPSG:" + std::to_string(m_code);
    case Authority::Ogc:
        return m_code == kOgcCrs84 ? "OGC:CRS84" : "OGC:CRS84h";
    case Authority::Local:
        break;
    }
    return "ENU:" + formatNumber(m_frame.latDeg) + "," + formatNumber(m_frame.lonDeg) + "," +
           formatNumber(m_frame.heightM);
}

std::string Srs::name() const {
    using detail::formatNumber;
    if (m_entry == nullptr) {
        return shortId();
    }
    if (m_authority == Authority::Local) {
        return m_entry->name + " at lat " + formatNumber(m_frame.latDeg) + " deg, lon " +
               formatNumber(m_frame.lonDeg) + " deg, h " + formatNumber(m_frame.heightM) + " m";
    }
    return m_entry->name;
}

std::optional<int> Srs::epsgCode() const {
    return m_authority == Authority::Epsg ? std::optional<int>(m_code) : std::nullopt;
}

std::optional<LocalFrame> Srs::localFrame() const {
    return m_authority == Authority::Local ? std::optional<LocalFrame>(m_frame) : std::nullopt;
}

SrsKind Srs::kind() const { return m_entry ? m_entry->kind : SrsKind::Unknown; }

int Srs::dimension() const { return int(axes().size()); }

std::span<const Axis> Srs::axes() const {
    return m_entry ? std::span<const Axis>(m_entry->axes) : std::span<const Axis>();
}

std::string Srs::axisLabels() const {
    std::string s;
    for (const Axis& a : axes()) {
        s += (s.empty() ? "" : " ") + a.label;
    }
    return s;
}

std::string Srs::uomLabels() const {
    std::string s;
    for (const Axis& a : axes()) {
        s += (s.empty() ? "" : " ") + a.unit;
    }
    return s;
}

bool Srs::isConvertible() const {
    return m_entry != nullptr && m_entry->method != detail::Method::None;
}

bool operator==(const Srs& a, const Srs& b) {
    return a.m_authority == b.m_authority && a.m_code == b.m_code && a.m_frame == b.m_frame;
}

std::string convertibleSrsList() {
    return "EPSG:4326, EPSG:4979, OGC:CRS84, OGC:CRS84h (WGS 84 geographic), EPSG:4978 "
           "(geocentric), EPSG:32601-32660 and EPSG:32701-32760 (UTM), EPSG:32661, EPSG:32761, "
           "EPSG:5041, EPSG:5042 (UPS), local frames ENU:<lat>,<lon>,<h>, all on WGS 84, "
           "EPSG:4258, EPSG:4937, EPSG:25828-25838 (ETRS89 geographic and UTM, taken as WGS 84: "
           "about 1 m) and EPSG:28992, EPSG:7415 (Amersfoort / RD New, about 1 m horizontally; "
           "heights pass unchanged)";
}

} // namespace strata::srs
