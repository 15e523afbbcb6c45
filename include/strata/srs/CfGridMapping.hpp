#pragma once
/// @file CfGridMapping.hpp
/// @brief How a NetCDF writer describes a CRS by the CF conventions (section 5.6): the
/// attributes of the grid mapping variable, an OGC WKT 1 string (CF `crs_wkt`, what GDAL and
/// QGIS read first), and the standard names and units of the x and y coordinate variables.
///
/// Written from Strata's own table, without PROJ, for the horizontal CRSs whose defining
/// parameters are fixed: WGS 84 geographic (EPSG:4326, 4979, OGC:CRS84, CRS84h), UTM zones on
/// WGS 84 (EPSG:32601-32660, 32701-32760), UPS (EPSG:32661, 32761, 5041, 5042), ETRS89
/// (EPSG:4258, 4937, UTM 25828-25838, LAEA Europe 3035), RD New (EPSG:28992, and the horizontal
/// part of 7415), British National Grid (EPSG:27700), Belgian Lambert 72 (EPSG:31370) and
/// Lambert-93 (EPSG:2154).
/// Datum shifts (towgs84) are not written: the EPSG code in the WKT lets a reader with PROJ
/// find them.

#include "strata/srs/Srs.hpp"

#include <optional>
#include <string>
#include <vector>

namespace strata::srs {

/// One numeric attribute of a CF grid mapping variable.
struct CfParameter {
    std::string name;           ///< CF attribute name, e.g. "false_easting"
    std::vector<double> values; ///< degrees for angles, metres for lengths; 2 standard parallels
};

/// The CF description of a horizontal CRS.
struct CfGridMapping {
    /// CF grid_mapping_name: "latitude_longitude", "transverse_mercator",
    /// "polar_stereographic", "oblique_stereographic", "lambert_conformal_conic" or
    /// "lambert_azimuthal_equal_area".
    std::string gridMappingName;
    /// Projection and ellipsoid parameters by their CF names (semi_major_axis in metres,
    /// inverse_flattening, longitude_of_prime_meridian and the projection's own).
    std::vector<CfParameter> parameters;
    /// OGC WKT 1 of the CRS with its EPSG authority, for the crs_wkt attribute.
    std::string crsWkt;
    /// Standard name of the x coordinate: "projection_x_coordinate" or "longitude".
    std::string xStandardName;
    /// Standard name of the y coordinate: "projection_y_coordinate" or "latitude".
    std::string yStandardName;
    /// CF units of x: "m" or "degrees_east".
    std::string xUnits;
    /// CF units of y: "m" or "degrees_north".
    std::string yUnits;
};

/// The CF grid mapping of `srs`'s horizontal CRS (a compound CRS: its horizontal part), or
/// nothing where Strata cannot write one (geocentric, local ENU, vertical, codes outside its
/// table). x is the easting or longitude, y the northing or latitude, whatever the CRS's own
/// axis order.
std::optional<CfGridMapping> cfGridMapping(const Srs& srs);

} // namespace strata::srs
