#pragma once
// Small BRO XML documents for the tests, written from the public BRO schemas (dsbhr-gt 2.1,
// dsbhrg 3.1, dsbhr 2.0 and their isbhr* registration forms) as geost and other BRO parsers
// read them: only the elements the reader uses, in schema order, one element per line so line
// numbers in messages can be checked.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace strata::test::bro {

/// One layer: upper and lower boundary (metres below the surface) and a soil name (empty:
/// the soil element is left out).
struct Layer {
    double upper = 0.0;
    double lower = 0.0;
    std::string soil;
};

/// One borehole to write.
struct Hole {
    std::string id = "BHR000000000001";                                 ///< broId (empty: none)
    std::optional<std::pair<double, double>> rd{{155000.5, 463000.25}}; ///< RD New x, y
    std::optional<std::pair<double, double>> etrs{{52.1, 5.3}};         ///< ETRS89 lat, lon
    std::optional<double> offset = 1.25;                                ///< surface, metres (NAP)
    std::string datum = "NAP"; ///< verticalDatum (empty: none)
    std::vector<Layer> layers{{0.0, 1.2, "zand"}, {1.2, 3.5, "klei"}};
};

/// The namespace URIs and prefixes of one registration object.
struct Dialect {
    std::string dsUri;  ///< dispatch namespace, e.g. http://www.broservices.nl/xsd/dsbhr-gt/2.1
    std::string isUri;  ///< registration request namespace
    std::string comUri; ///< common namespace of the object's elements
    std::string object; ///< dispatch object element, e.g. BHR_GT_O
    std::string report; ///< source document element of a registrationRequest
    std::string kind;   ///< "gt", "g" or "p": element names of the layers and soil
};

/// BHR-GT (geotechnical), BHR-G (geological) and BHR-P (pedological) dialects.
Dialect gt();
Dialect g();
Dialect p();

/// Prefixes to write the document with ("" = default namespace where allowed).
struct Prefixes {
    std::string ds = "";        ///< object namespace (dispatch or registration)
    std::string com = "bhrcom"; ///< the object's common namespace
    std::string brocom = "brocom";
    std::string gml = "gml";
};

/// A dispatchDataResponse holding `holes` (one dispatchDocument each).
std::string dispatch(const Dialect& d, const std::vector<Hole>& holes, const Prefixes& px = {});

/// A registrationRequest holding one hole (its id as objectIdAccountableParty, not broId).
std::string registration(const Dialect& d, const Hole& hole, const Prefixes& px = {});

/// 1-based line of the first occurrence of `needle` in `text` (0 if absent).
long lineOf(const std::string& text, const std::string& needle);

} // namespace strata::test::bro
