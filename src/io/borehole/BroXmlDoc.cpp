// The BRO XML walk: one pass over the document with the hardened XmlIn cursor. Borehole objects
// are found wherever they are (dispatchDocument, sourceDocument, or the root itself), so both
// delivery forms and all three registration objects go through the same code; the element
// names that differ between them are listed below.

#include "io/borehole/BroXmlDoc.hpp"

#include "io/borehole/TextTable.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/SourceLocation.hpp"

#include <algorithm>
#include <string_view>

namespace strata::io::detail {

namespace {

using xml::XmlIn;
using xml::XmlNode;

/// Soil name elements, best first: BHR-GT geotechnicalSoilName (archive BHR-GT data, IMBRO/A,
/// may leave it nil and give the NEN 5104 name), BHR-G soilNameNEN5104, BHR-P standardSoilName
/// (of the first layerComponent, the main one).
constexpr std::string_view kSoilNames[] = {"geotechnicalSoilName", "soilNameNEN5104",
                                           "standardSoilName"};

/// Layer elements: BHR-GT bhrgtcom:layer, BHR-G bhrgcom:layer holding a bhrgcom:Layer (one
/// layer, not two), BHR-P bhrcommon:soilLayer.
bool isLayerName(std::string_view local) {
    return local == "layer" || local == "Layer" || local == "soilLayer";
}

bool isBro(std::string_view ns) { return ns.find("broservices.nl/xsd/") != std::string_view::npos; }
bool isGml(std::string_view ns) { return ns.starts_with("http://www.opengis.net/gml"); }

/// A borehole object: BHR_GT_O, BHR_G_O, BHR_O (dispatch) or BHR_*_CompleteReport_* (request).
bool isObject(const XmlIn& in) {
    return in.kind() == XmlNode::Start && isBro(in.ns()) && in.local().starts_with("BHR_");
}

/// The registration object from its namespace: dsbhr-gt / isbhr-gt / bhrgtcommon are BHR-GT,
/// dsbhrg / isbhrg / bhrgcommon BHR-G, dsbhr / isbhr (pedological) BHR-P.
std::string kindOf(std::string_view ns) {
    if (ns.find("bhr-gt") != std::string_view::npos || ns.find("bhrgt") != std::string_view::npos)
        return "BHR-GT";
    if (ns.find("bhrg") != std::string_view::npos)
        return "BHR-G";
    return "BHR-P";
}

/// Trim XML white space (a value may be indented across lines).
std::string xmlTrim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    return std::string(s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1));
}

std::string where(const XmlIn& in) {
    const SourceLocation at{in.source().path.string(),
                            std::uint32_t(std::max(0L, in.here().line))};
    return at.str();
}

/// A length in metres: BRO writes uom="m" on every depth and offset; another unit is refused
/// rather than guessed.
double metres(XmlIn& in) {
    const std::string name(in.local());
    if (auto uom = in.attr("uom"); uom && xmlTrim(*uom) != "m")
        in.fail(name + " is in '" + *uom + "'; BRO depths and offsets are in metres (uom=\"m\")");
    const auto at = in.here();
    const std::string text = xmlTrim(in.readText());
    auto v = parseNumber(text);
    if (!v)
        in.failAt(at, name + " '" + text + "' is not a number");
    return *v;
}

/// The numbers of a gml:pos.
std::vector<double> positionNumbers(XmlIn& in) {
    const auto at = in.here();
    const std::string text = in.readText();
    std::vector<double> coords;
    std::size_t pos = 0;
    while ((pos = text.find_first_not_of(" \t\r\n", pos)) != std::string::npos) {
        const auto end = std::min(text.find_first_of(" \t\r\n", pos), text.size());
        auto v = parseNumber(std::string_view(text).substr(pos, end - pos));
        if (!v)
            in.failAt(at, "gml:pos '" + xmlTrim(text) + "' is not a list of numbers");
        if (coords.size() == 3)
            in.failAt(at, "gml:pos '" + xmlTrim(text) + "' has more than 3 coordinates");
        coords.push_back(*v);
        pos = end;
    }
    if (coords.size() < 2)
        in.failAt(at, "gml:pos '" + xmlTrim(text) + "' needs 2 coordinates");
    return coords;
}

/// Reads one borehole object, the cursor on its start tag, up to its end tag.
class HoleReader {
  public:
    explicit HoleReader(XmlIn& in) : m_in(in) {
        m_hole.kind = kindOf(in.ns());
        m_hole.source = where(in);
    }

    BroHole read() {
        if (m_in.isEmpty())
            return m_hole;
        while (m_in.next()) {
            if (m_in.kind() == XmlNode::Start)
                onStart();
            else if (m_in.kind() == XmlNode::End && !onEnd())
                break;
        }
        if (m_hole.id.empty())
            m_hole.id = m_party;
        return std::move(m_hole);
    }

  private:
    bool within(std::string_view name) const {
        return std::find(m_path.begin(), m_path.end(), name) != m_path.end();
    }

    /// Handle a start tag; elements whose text is read are consumed to their end tag.
    void onStart() {
        const std::string_view ns = m_in.ns();
        const std::string local(m_in.local());
        const bool delivered = within("deliveredLocation");
        if ((delivered || within("standardizedLocation")) && (isBro(ns) || isGml(ns))) {
            if (auto srs = m_in.attr("srsName"))
                m_srsName = xmlTrim(*srs);
            if (isGml(ns) && local == "pos") {
                readPosition(delivered ? m_hole.delivered : m_hole.standardized);
                return;
            }
        }
        if (isBro(ns) && consumeBro(local))
            return;
        if (!m_in.isEmpty())
            m_path.push_back(local);
    }

    /// A BRO element of interest; true if its content was read.
    bool consumeBro(const std::string& local) {
        if (local == "broId") {
            m_hole.id = xmlTrim(m_in.readText());
            return true;
        }
        if (local == "objectIdAccountableParty") {
            m_party = xmlTrim(m_in.readText());
            return true;
        }
        if (within("deliveredVerticalPosition"))
            return consumeVertical(local);
        if (!within("boreholeSampleDescription"))
            return false;
        if (local == "descriptiveBoreholeLog" && ++m_hole.logs == 2)
            m_hole.ignoredLogSource = where(m_in);
        if (m_layerAt)
            return consumeLayerPart(local);
        if (isLayerName(local) && m_hole.logs <= 1) {
            if (m_in.isEmpty())
                m_in.fail("an empty " + local + " (no upperBoundary, lowerBoundary or soil)");
            m_layerAt = m_path.size();
            m_layer = {};
            m_layer.source = where(m_in);
        }
        return false;
    }

    bool consumeVertical(const std::string& local) {
        if (local == "offset") {
            m_hole.offsetSource = where(m_in);
            m_hole.offsetM = metres(m_in);
            return true;
        }
        if (local == "verticalDatum") {
            m_hole.verticalDatum = xmlTrim(m_in.readText());
            return true;
        }
        return false;
    }

    /// Boundaries and soil names inside an open layer (the first of each counts).
    bool consumeLayerPart(const std::string& local) {
        if (local == "upperBoundary" || local == "lowerBoundary") {
            auto& slot = local == "upperBoundary" ? m_layer.upperM : m_layer.lowerM;
            const double v = metres(m_in);
            if (!slot)
                slot = v;
            return true;
        }
        for (std::size_t k = 0; k < std::size(kSoilNames); ++k) {
            if (local != kSoilNames[k])
                continue;
            std::string name = xmlTrim(m_in.readText()); // nil (xsi:nil) names are empty
            if (!name.empty() && k < m_soilRank) {
                m_layer.soilName = std::move(name);
                m_soilRank = k;
            }
            return true;
        }
        return false;
    }

    void readPosition(std::optional<BroPosition>& slot) {
        BroPosition p;
        p.srsName = m_srsName;
        p.source = where(m_in);
        p.coords = positionNumbers(m_in);
        if (!slot) // a second point in the same location is not BRO; the first counts
            slot = std::move(p);
    }

    /// Handle an end tag; false at the end of the object.
    bool onEnd() {
        if (m_path.empty())
            return false;
        const std::string closed = std::move(m_path.back());
        m_path.pop_back();
        if (closed == "deliveredLocation" || closed == "standardizedLocation")
            m_srsName.clear();
        if (m_layerAt && m_path.size() == *m_layerAt) {
            m_hole.layers.push_back(std::move(m_layer));
            m_layerAt.reset();
            m_soilRank = std::size(kSoilNames);
        }
        return true;
    }

    XmlIn& m_in;
    BroHole m_hole;
    std::vector<std::string> m_path;      // local names of the open elements inside the object
    std::string m_srsName;                // srsName seen in the open location element
    std::string m_party;                  // objectIdAccountableParty, the id if there is no broId
    std::optional<std::size_t> m_layerAt; // m_path size where the open layer started
    BroLayer m_layer;
    std::size_t m_soilRank = std::size(kSoilNames); // rank of m_layer.soilName in kSoilNames
};

/// Give holes without an id one: the registrationRequest's requestReference for a single
/// object (what the contractor calls it), else "<kind>-<n>".
void nameHoles(std::vector<BroHole>& holes, const std::string& requestReference) {
    for (std::size_t k = 0; k < holes.size(); ++k) {
        auto& h = holes[k];
        if (!h.id.empty())
            continue;
        const bool useRef = holes.size() == 1 && !requestReference.empty() &&
                            requestReference != "-"; // dispatch responses write "-"
        h.id = useRef ? requestReference : h.kind + "-" + std::to_string(k + 1);
    }
}

} // namespace

std::vector<BroHole> parseBroXml(const xml::XmlSource& source) {
    XmlIn in(source);
    bool atRoot = false;
    while (!atRoot && in.next())
        atRoot = in.kind() == XmlNode::Start;
    if (!atRoot)
        in.fail("the document has no root element");
    const auto rootWhere = in.here();
    const std::string root = "{" + std::string(in.ns()) + "}" + std::string(in.local());
    if (!isBro(in.ns()))
        in.fail("not a BRO XML document: the root element is " + root +
                "; expected a dispatchDataResponse or registrationRequest in a "
                "http://www.broservices.nl/xsd/ namespace");
    std::vector<BroHole> holes;
    std::string requestReference;
    do {
        if (isObject(in))
            holes.push_back(HoleReader(in).read());
        else if (in.kind() == XmlNode::Start && isBro(in.ns()) && in.local() == "requestReference")
            requestReference = xmlTrim(in.readText());
    } while (in.next());
    if (holes.empty())
        in.failAt(rootWhere, "no BRO borehole in " + root +
                                 ": expected BHR_GT_O, BHR_G_O or BHR_O objects (BHR-GT, BHR-G, "
                                 "BHR-P dispatch) or a BHR_* source document (registration)");
    nameHoles(holes, requestReference);
    return holes;
}

} // namespace strata::io::detail
