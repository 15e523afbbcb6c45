#pragma once
// Private to io/gml: the 3-D CRS an SBRT-GML file names for a model's SRS, with axis labels in
// that CRS's own axis order (schema/README.md, "Coordinate reference systems").

#include <array>
#include <string>

namespace strata::io::gml {

/// Which model coordinate a CRS axis carries.
enum class AxisRole : unsigned char { X, Y, Height };

/// The CRS of the coverage and of every partition.
struct CrsAxes {
    std::string uri;                   ///< srsName: an OGC CRS URI (compound if need be)
    std::array<std::string, 3> labels; ///< axis labels in CRS order
    std::array<std::string, 3> uoms;   ///< uomLabel of each axis
    std::array<AxisRole, 3> roles;     ///< model coordinate of each CRS axis
    /// CRS axis index carrying a model coordinate.
    int axisOf(AxisRole role) const {
        for (int a = 0; a < 3; ++a)
            if (roles[a] == role)
                return a;
        return 2;
    }
    /// The labels separated by spaces, as in axisLabels attributes.
    std::string labelList() const { return labels[0] + " " + labels[1] + " " + labels[2]; }
};

/// URI used when the model names no SRS (or one that is not an EPSG code or a URI).
inline constexpr const char* kUnspecifiedCrs = "http://strata.example.org/sbrt/1.0/crs/unspecified";
/// Vertical component used with a 2-D horizontal CRS: heights above an unnamed datum.
inline constexpr const char* kUnspecifiedHeight =
    "http://strata.example.org/sbrt/1.0/crs/unspecified-height";

/// The CRS for an SRS identifier as the model holds it ("EPSG:7415", "EPSG:4326", an OGC URI
/// or URN, "" or anything else). Known EPSG codes get their own axis order and labels; an
/// unknown EPSG code is taken as easting/northing in metres; a 2-D CRS is compounded with
/// kUnspecifiedHeight.
CrsAxes crsForSrs(const std::string& srs);

} // namespace strata::io::gml
