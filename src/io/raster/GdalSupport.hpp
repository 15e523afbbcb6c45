#pragma once
// Private to io/raster: GDAL registration, errors captured instead of printed, and SRS
// identifiers from GDAL spatial references.

#include <ogr_spatialref.h>

#include <string>

namespace strata::io::detail {

/// Register GDAL's drivers once per process.
void ensureGdalRegistered();

/// While alive, GDAL errors are kept (not printed) so they can go into an exception.
class GdalErrorScope {
  public:
    GdalErrorScope();
    ~GdalErrorScope();
    GdalErrorScope(const GdalErrorScope&) = delete;
    GdalErrorScope& operator=(const GdalErrorScope&) = delete;
    /// GDAL's last error message, or "" if none.
    std::string lastMessage() const;
};

/// "AUTH:CODE" if the CRS (or the source of a bound CRS) has an authority code, is
/// identified by GDAL, or matches exactly one catalogue CRS with full confidence; else its
/// PROJ string; else "". EPSG:4326 becomes "OGC:CRS84" because GDAL's geotransforms are in
/// longitude, latitude order.
std::string srsIdentifier(const OGRSpatialReference& srs);

/// The CRS as WKT2 (2019), or "" if it cannot be exported.
std::string srsWkt(const OGRSpatialReference& srs);

} // namespace strata::io::detail
