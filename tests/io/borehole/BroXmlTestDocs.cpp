#include "io/borehole/BroXmlTestDocs.hpp"

#include <sstream>

namespace strata::test::bro {

namespace {

const std::string kBro = "http://www.broservices.nl/xsd/";
const std::string kRd = "urn:ogc:def:crs:EPSG::28992";
const std::string kEtrs = "urn:ogc:def:crs:EPSG::4258";

std::string q(const std::string& prefix, const std::string& name) {
    return prefix.empty() ? name : prefix + ":" + name;
}

std::string num(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}

/// Writes one element per line, with the prefixes of a document.
class Writer {
  public:
    Writer(const Dialect& d, const Prefixes& px, std::string objectPrefix)
        : m_d(d), m_px(px), m_o(std::move(objectPrefix)) {}

    std::string str() const { return m_out.str(); }
    void line(const std::string& s) { m_out << s << "\n"; }

    /// <o:name> ... for object-level elements.
    std::string o(const std::string& name) const { return q(m_o, name); }
    std::string c(const std::string& name) const { return q(m_px.com, name); }
    std::string b(const std::string& name) const { return q(m_px.brocom, name); }
    std::string gm(const std::string& name) const { return q(m_px.gml, name); }

    void location(const std::string& wrapper, const std::string& srs, double a, double bb,
                  bool standardized) {
        line("<" + o(wrapper) + ">");
        const std::string pos =
            "<" + gm("pos") + ">" + num(a) + " " + num(bb) + "</" + gm("pos") + ">";
        if (standardized) {
            line("<" + b("location") + " srsName=\"" + srs + "\" " + gm("id") + "=\"s1\">");
            line(pos);
            line("</" + b("location") + ">");
        } else if (m_d.kind == "p") { // bhrcommon:location carries the srsName itself
            line("<" + c("location") + " srsName=\"" + srs + "\" " + gm("id") + "=\"d1\">");
            line(pos);
            line("</" + c("location") + ">");
        } else {
            line("<" + c("location") + ">");
            line("<" + gm("Point") + " srsName=\"" + srs + "\" " + gm("id") + "=\"d1\">");
            line(pos);
            line("</" + gm("Point") + ">");
            line("</" + c("location") + ">");
        }
        line("</" + o(wrapper) + ">");
    }

    void vertical(const Hole& h) {
        if (!h.offset)
            return;
        line("<" + o("deliveredVerticalPosition") + ">");
        line("<" + c("localVerticalReferencePoint") + " codeSpace=\"urn:bro:LocalVertical" +
             "ReferencePoint\">maaiveld</" + c("localVerticalReferencePoint") + ">");
        line("<" + c("offset") + " uom=\"m\">" + num(*h.offset) + "</" + c("offset") + ">");
        if (!h.datum.empty())
            line("<" + c("verticalDatum") + " codeSpace=\"urn:bro:VerticalDatum\">" + h.datum +
                 "</" + c("verticalDatum") + ">");
        line("</" + o("deliveredVerticalPosition") + ">");
    }

    void bound(const std::string& name, double v) {
        line("<" + c(name) + " uom=\"m\">" + num(v) + "</" + c(name) + ">");
    }

    void layer(const Layer& l) {
        const std::string soilTag = m_d.kind == "gt"  ? "geotechnicalSoilName"
                                    : m_d.kind == "g" ? "soilNameNEN5104"
                                                      : "standardSoilName";
        const std::string soil = "<" + c(soilTag) + " codeSpace=\"urn:bro:SoilName\">" + l.soil +
                                 "</" + c(soilTag) + ">";
        if (m_d.kind == "p") {
            line("<" + c("soilLayer") + ">");
            bound("upperBoundary", l.upper);
            bound("lowerBoundary", l.lower);
            line("<" + c("anthropogenic") + ">nee</" + c("anthropogenic") + ">");
            if (!l.soil.empty()) {
                line("<" + c("layerComponent") + ">");
                line("<" + c("horizonCode") + ">Cg</" + c("horizonCode") + ">");
                line("<" + c("soilType") + ">");
                line(soil);
                line("</" + c("soilType") + ">");
                line("</" + c("layerComponent") + ">");
            }
            line("</" + c("soilLayer") + ">");
            return;
        }
        const bool g = m_d.kind == "g";
        line("<" + c("layer") + ">");
        if (g)
            line("<" + c("Layer") + " " + gm("id") + "=\"l\">");
        bound("upperBoundary", l.upper);
        bound("lowerBoundary", l.lower);
        if (!l.soil.empty()) {
            line("<" + c("soil") + ">");
            line(soil);
            line("</" + c("soil") + ">");
        }
        if (g)
            line("</" + c("Layer") + ">");
        line("</" + c("layer") + ">");
    }

    void description(const Hole& h) {
        line("<" + o("boreholeSampleDescription") + ">");
        if (m_d.kind == "p") {
            line("<" + c("result") + ">");
            for (const auto& l : h.layers)
                layer(l);
            line("</" + c("result") + ">");
        } else {
            const bool g = m_d.kind == "g";
            if (g)
                line("<" + c("BoreholeSampleDescription") + " " + gm("id") + "=\"b\">");
            line("<" + c("descriptiveBoreholeLog") + ">");
            if (g)
                line("<" + c("DescriptiveBoreholeLog") + " " + gm("id") + "=\"d\">");
            for (const auto& l : h.layers)
                layer(l);
            if (g)
                line("</" + c("DescriptiveBoreholeLog") + ">");
            line("</" + c("descriptiveBoreholeLog") + ">");
            if (g)
                line("</" + c("BoreholeSampleDescription") + ">");
        }
        line("</" + o("boreholeSampleDescription") + ">");
    }

    std::string namespaces(const std::string& rootUri) const {
        const std::string ds = m_px.ds.empty() ? "xmlns" : "xmlns:" + m_px.ds;
        return ds + "=\"" + rootUri + "\" xmlns:" + m_px.com + "=\"" + m_d.comUri +
               "\" xmlns:" + m_px.brocom + "=\"" + kBro + "brocommon/3.0\" xmlns:" + m_px.gml +
               "=\"http://www.opengis.net/gml/3.2\"";
    }

  private:
    const Dialect& m_d;
    const Prefixes& m_px;
    std::string m_o;
    std::ostringstream m_out;
};

} // namespace

Dialect gt() {
    return {kBro + "dsbhr-gt/2.1",      kBro + "isbhr-gt/2.1",
            kBro + "bhrgtcommon/2.1",   "BHR_GT_O",
            "BHR_GT_CompleteReport_V1", "gt"};
}
Dialect g() {
    return {kBro + "dsbhrg/3.1", kBro + "isbhrg/3.1",    kBro + "bhrgcommon/3.1",
            "BHR_G_O",           "BHR_G_CompleteReport", "g"};
}
Dialect p() {
    return {kBro + "dsbhr/2.0",      kBro + "isbhr/2.0",
            kBro + "bhrcommon/2.0",  "BHR_O",
            "BHR_CompleteReport_V1", "p"};
}

std::string dispatch(const Dialect& d, const std::vector<Hole>& holes, const Prefixes& px) {
    Writer w(d, px, px.ds);
    w.line("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    w.line("<" + w.o("dispatchDataResponse") + " " + w.namespaces(d.dsUri) + ">");
    w.line("<" + w.b("responseType") + ">dispatch</" + w.b("responseType") + ">");
    w.line("<" + w.b("requestReference") + ">-</" + w.b("requestReference") + ">");
    int n = 0;
    for (const auto& h : holes) {
        w.line("<" + w.o("dispatchDocument") + ">");
        w.line("<" + w.o(d.object) + " " + w.gm("id") + "=\"BRO_" + std::to_string(++n) + "\">");
        if (!h.id.empty())
            w.line("<" + w.b("broId") + ">" + h.id + "</" + w.b("broId") + ">");
        if (h.rd)
            w.location("deliveredLocation", kRd, h.rd->first, h.rd->second, false);
        w.vertical(h);
        if (h.etrs)
            w.location("standardizedLocation", kEtrs, h.etrs->first, h.etrs->second, true);
        w.description(h);
        w.line("</" + w.o(d.object) + ">");
        w.line("</" + w.o("dispatchDocument") + ">");
    }
    w.line("</" + w.o("dispatchDataResponse") + ">");
    return w.str();
}

std::string registration(const Dialect& d, const Hole& h, const Prefixes& px) {
    Writer w(d, px, px.ds);
    w.line("<?xml version=\"1.0\"?>");
    w.line("<" + w.o("registrationRequest") + " " + w.namespaces(d.isUri) + ">");
    w.line("<" + w.b("requestReference") + ">request-1</" + w.b("requestReference") + ">");
    w.line("<" + w.b("deliveryAccountableParty") + ">27364178</" + w.b("deliveryAccountableParty") +
           ">");
    w.line("<" + w.o("sourceDocument") + ">");
    w.line("<" + w.o(d.report) + " " + w.gm("id") + "=\"id_0001\">");
    // Contractors' software writes the description first, as in the real Wiertsema file.
    w.description(h);
    if (!h.id.empty())
        w.line("<" + w.o("objectIdAccountableParty") + ">" + h.id + "</" +
               w.o("objectIdAccountableParty") + ">");
    if (h.rd)
        w.location("deliveredLocation", kRd, h.rd->first, h.rd->second, false);
    else if (h.etrs)
        w.location("deliveredLocation", kEtrs, h.etrs->first, h.etrs->second, false);
    w.vertical(h);
    w.line("</" + w.o(d.report) + ">");
    w.line("</" + w.o("sourceDocument") + ">");
    w.line("</" + w.o("registrationRequest") + ">");
    return w.str();
}

long lineOf(const std::string& text, const std::string& needle) {
    const auto at = text.find(needle);
    if (at == std::string::npos)
        return 0;
    long line = 1;
    for (std::size_t k = 0; k < at; ++k)
        line += text[k] == '\n';
    return line;
}

} // namespace strata::test::bro
