// BRO XML boreholes into a BoreholeSet: one SRS for the whole file (RD New when every hole has
// it, else ETRS89 latitude/longitude, never a datum shift: the srs layer converts neither), the
// surface elevation from the vertical offset (NAP), the layers through BoreholeCollector.

#include "io/borehole/BoreholeCollector.hpp"
#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/BroXmlDoc.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/srs/Srs.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <limits>

namespace strata::io::detail {

namespace {

/// RD New, the SRS contractors deliver Dutch positions in.
constexpr int kRdNew = 28992;
/// ETRS89 geographic, the SRS of the BRO's standardizedLocation.
constexpr int kEtrs89 = 4258;

/// The EPSG code of a position's srsName, read by the srs layer.
int epsgOf(const BroPosition& p) {
    if (p.srsName.empty())
        throw ParseError(p.source + ": the location has no srsName, so its SRS is unknown");
    try {
        if (auto code = srs::Srs::parse(p.srsName).epsgCode())
            return *code;
    } catch (const Error& e) {
        throw ParseError(p.source + ": srsName '" + p.srsName + "': " + e.what());
    }
    throw ParseError(p.source + ": srsName '" + p.srsName + "' is not an EPSG SRS");
}

/// The hole's position in EPSG `code`, if it has one.
const BroPosition* positionIn(const BroHole& h, int code) {
    for (const auto* p : {&h.delivered, &h.standardized})
        if (*p && epsgOf(**p) == code)
            return &**p;
    return nullptr;
}

std::string codesOf(const BroHole& h) {
    std::string s;
    for (const auto* p : {&h.delivered, &h.standardized})
        if (*p)
            s += (s.empty() ? "EPSG:" : ", EPSG:") + std::to_string(epsgOf(**p));
    return s;
}

/// The SRS all placed holes share: the one asked for, else RD New, else ETRS89, else any
/// code the first hole has that all share. ParseError when they share none.
int chooseSrs(const std::vector<const BroHole*>& placed, const std::string& asked,
              const std::string& file) {
    std::vector<int> order;
    if (!asked.empty()) {
        auto code = srs::Srs::parse(asked).epsgCode();
        if (!code)
            throw ValueError("--srs " + asked +
                             ": BRO positions are EPSG SRSs (RD New EPSG:28992"
                             " or ETRS89 EPSG:4258)");
        order = {*code};
    } else {
        order = {kRdNew, kEtrs89};
        for (const auto* p : {&placed.front()->delivered, &placed.front()->standardized})
            if (*p)
                order.push_back(epsgOf(**p));
    }
    for (int code : order) {
        bool all = true;
        for (const BroHole* h : placed)
            all = all && positionIn(*h, code);
        if (all)
            return code;
    }
    for (const BroHole* h : placed)
        if (!positionIn(*h, order.front()))
            throw ParseError(h->source + ": borehole '" + h->id +
                             "' has no position in EPSG:" + std::to_string(order.front()) +
                             " (it gives " + codesOf(*h) + ") and " + file +
                             " has no SRS every borehole gives; Strata does "
                             "not convert between RD New and ETRS89: read the holes separately");
    throw ParseError(file + ": the boreholes share no SRS");
}

/// x (east) and y (north) of a position in the chosen SRS, through its axis order.
void place(const BroPosition& p, const srs::Srs& crs, field::Borehole& b) {
    const auto axes = crs.axes();
    int east = -1, north = -1;
    for (std::size_t k = 0; k < axes.size() && k < p.coords.size(); ++k) {
        if (axes[k].direction == srs::AxisDirection::East)
            east = int(k);
        if (axes[k].direction == srs::AxisDirection::North)
            north = int(k);
    }
    if (east < 0 || north < 0)
        throw UnsupportedError(p.source + ": Strata does not know the east and north axes of " +
                               crs.shortId() +
                               "; BRO positions are read in RD New (EPSG:28992)"
                               " or ETRS89 (EPSG:4258)");
    b.x = p.coords[std::size_t(east)];
    b.y = p.coords[std::size_t(north)];
    const bool geographic =
        crs.kind() == srs::SrsKind::Geographic2D || crs.kind() == srs::SrsKind::Geographic3D;
    if (geographic && !(std::fabs(b.y) <= 90.0 && std::fabs(b.x) <= 360.0))
        throw ValueError(p.source + ": latitude " + fmt(b.y) + ", longitude " + fmt(b.x) +
                         " degrees is not a position on the Earth");
}

/// The file-level note of geographic positions: what happened to the datum.
void noteGeographic(const srs::Srs& crs, std::size_t withoutRd, std::size_t placed,
                    const std::string& file, BoreholeCollector& out) {
    std::string why = withoutRd == 0 ? "as asked"
                                     : std::to_string(withoutRd) + " of " + std::to_string(placed) +
                                           " boreholes give no RD New (EPSG:28992) position";
    out.note(field::ReadNoteKind::AssumedSrs, "", file,
             "positions are read as " + crs.name() + " latitude/longitude (" + crs.shortId() +
                 "), x = longitude and y = latitude in degrees (" + why +
                 "); no datum transformation was made: the srs layer carries RD New and " +
                 crs.name() + " but converts neither, so cell sizes are in degrees");
}

/// The collar elevation from the vertical offset; false if the hole is left out.
bool surface(const BroHole& h, const BoreholeReadOptions& options, field::Borehole& b,
             BoreholeCollector& out) {
    if (!h.offsetM) {
        if (options.keepMissingGroundLevel) {
            b.collarZ = std::numeric_limits<double>::quiet_NaN();
            return true;
        }
        out.note(field::ReadNoteKind::MissingGroundLevel, h.id, h.source,
                 "borehole '" + h.id +
                     "' has no deliveredVerticalPosition offset (surface "
                     "elevation), so it was left out");
        return false;
    }
    b.collarZ = *h.offsetM;
    if (h.verticalDatum.empty())
        out.note(field::ReadNoteKind::AssumedSrs, h.id, h.offsetSource,
                 "borehole '" + h.id + "' gives no verticalDatum: its offset " + fmt(*h.offsetM) +
                     " m is taken as metres above NAP");
    else if (asciiLower(h.verticalDatum) != "nap")
        out.note(field::ReadNoteKind::AssumedSrs, h.id, h.offsetSource,
                 "borehole '" + h.id + "': the surface elevation " + fmt(*h.offsetM) +
                     " m is relative to " + h.verticalDatum +
                     ", not NAP; it was kept as "
                     "delivered (Strata has no " +
                     h.verticalDatum +
                     "-NAP model), so it is "
                     "not comparable with elevations on NAP");
    return true;
}

/// A readable name for a BRO soil code: its camelCase words spaced, "zwakZandigSilt" ->
/// "zwak zandig silt" (the code stays the unit's code; a legend CSV can rename it).
std::string soilWords(const std::string& code) {
    std::string name;
    for (char c : code) {
        if (c >= 'A' && c <= 'Z' && !name.empty()) {
            name += ' ';
            c = char(c - 'A' + 'a');
        }
        name += c;
    }
    return name;
}

void addLayers(const BroHole& h, BoreholeCollector& out) {
    if (h.logs > 1)
        out.note(field::ReadNoteKind::ColumnChoice, h.id, h.ignoredLogSource,
                 "borehole '" + h.id + "' has " + std::to_string(h.logs) +
                     " descriptive borehole logs; the layers of the first were read");
    for (const auto& layer : h.layers) {
        for (const auto* bound : {"upperBoundary", "lowerBoundary"})
            if (!(bound[0] == 'u' ? layer.upperM : layer.lowerM))
                throw ParseError(layer.source + ": borehole '" + h.id + "': the layer has no " +
                                 bound + " (metres below the surface)");
        field::LogInterval v;
        v.topDepthM = *layer.upperM;
        v.baseDepthM = *layer.lowerM;
        v.unit = layer.soilName;
        out.nameUnit(v.unit, soilWords(v.unit));
        v.source = layer.source;
        out.addInterval(h.id, std::move(v));
    }
}

} // namespace

field::BoreholeSet readBroXmlSource(const xml::XmlSource& source,
                                    const BoreholeReadOptions& options) {
    const auto legends = readLegends(options.legendCsvs);
    const std::vector<BroHole> holes = parseBroXml(source);
    const std::string file = source.path.string();
    BoreholeCollector out("", options.strict);
    std::vector<const BroHole*> placed;
    for (const auto& h : holes) {
        if (h.delivered || h.standardized)
            placed.push_back(&h);
        else
            out.note(field::ReadNoteKind::MissingPosition, h.id, h.source,
                     "borehole '" + h.id +
                         "' has no deliveredLocation or standardizedLocation, "
                         "so it was left out");
    }
    if (placed.empty())
        return out.finish(legends, file);
    const srs::Srs crs = srs::Srs::epsg(chooseSrs(placed, options.srs, file));
    out.setSrs(crs.shortId());
    std::size_t withoutRd = 0;
    for (const BroHole* h : placed)
        withoutRd += positionIn(*h, kRdNew) == nullptr;
    if (crs.kind() == srs::SrsKind::Geographic2D || crs.kind() == srs::SrsKind::Geographic3D)
        noteGeographic(crs, withoutRd, placed.size(), file, out);
    for (const BroHole* h : placed) {
        field::Borehole b;
        b.id = h->id;
        b.source = h->source;
        place(*positionIn(*h, *crs.epsgCode()), crs, b);
        if (!surface(*h, options, b, out))
            continue;
        out.addCollar(std::move(b));
        addLayers(*h, out);
    }
    return out.finish(legends, file);
}

field::BoreholeSet readBroXml(const std::filesystem::path& path,
                              const BoreholeReadOptions& options) {
    return readBroXmlSource(xml::XmlSource{path, std::nullopt, "BRO XML"}, options);
}

} // namespace strata::io::detail
