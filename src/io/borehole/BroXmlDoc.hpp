#pragma once
// Private to io/borehole: BRO XML borehole documents (BHR-GT, BHR-G, BHR-P, delivered as a
// dispatchDataResponse or a registrationRequest) parsed into plain records. Elements are matched
// by local name and a broservices.nl (or OGC GML) namespace URI, never by prefix. No SRS choice
// and no depth check is made here: BroXmlRead.cpp does those for the whole file.

#include "io/common/XmlIn.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace strata::io::detail {

/// A gml:pos of a BRO location (deliveredLocation or standardizedLocation).
struct BroPosition {
    std::string srsName;        ///< srsName of the location or its gml:Point, as written
    std::vector<double> coords; ///< the gml:pos numbers, in the SRS's own axis order
    std::string source;         ///< "file:line" of the gml:pos
};

/// One layer of a descriptive borehole log.
struct BroLayer {
    std::optional<double> upperM; ///< upperBoundary, metres below the surface
    std::optional<double> lowerM; ///< lowerBoundary, metres below the surface
    std::string soilName;         ///< the layer's soil name; empty = unknown material
    std::string source;           ///< "file:line" of the layer's start tag
};

/// One BRO borehole object (BHR_GT_O, BHR_G_O, BHR_O, or a BHR_* source document).
struct BroHole {
    std::string id;                          ///< broId, else objectIdAccountableParty, else made up
    std::string kind;                        ///< "BHR-GT", "BHR-G" or "BHR-P", from the namespace
    std::string source;                      ///< "file:line" of the object's start tag
    std::optional<BroPosition> delivered;    ///< deliveredLocation (the contractor's SRS)
    std::optional<BroPosition> standardized; ///< standardizedLocation (ETRS89, from the BRO)
    std::optional<double> offsetM;           ///< deliveredVerticalPosition offset, metres
    std::string offsetSource;                ///< "file:line" of the offset
    std::string verticalDatum;               ///< verticalDatum text, e.g. "NAP"; empty if absent
    std::vector<BroLayer> layers;            ///< layers of the first descriptive log, file order
    std::size_t logs = 0;                    ///< descriptive borehole logs in the object
    std::string ignoredLogSource;            ///< "file:line" of the second log, if any
};

/// Parse a BRO XML document: every borehole object in it, in file order. ParseError
/// "file:line:column: problem" for malformed XML, a DOCTYPE, a non-BRO root, a file without
/// boreholes or a value that is not a number; IoError if the file cannot be read.
std::vector<BroHole> parseBroXml(const xml::XmlSource& source);

} // namespace strata::io::detail
