#include "io/raster/GdalSupport.hpp"

#include "io/raster/RasterDetail.hpp"

#include "strata/util/Error.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>

#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

namespace strata::io::detail {

void ensureGdalRegistered() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

GdalErrorScope::GdalErrorScope() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
}

GdalErrorScope::~GdalErrorScope() { CPLPopErrorHandler(); }

std::string GdalErrorScope::lastMessage() const {
    const char* m = CPLGetLastErrorMsg();
    return m ? m : "";
}

namespace {

std::string authorityOf(const OGRSpatialReference& srs) {
    const char* auth = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    if (!auth || !code)
        return {};
    std::string id = std::string(auth) + ":" + code;
    return id == "EPSG:4326" ? "OGC:CRS84" : id;
}

/// The only catalogue CRS GDAL matches with 100 % confidence, if exactly one does.
std::string exactMatch(const OGRSpatialReference& srs) {
    int count = 0;
    int* confidence = nullptr;
    OGRSpatialReferenceH* matches =
        OSRFindMatches(OGRSpatialReference::ToHandle(const_cast<OGRSpatialReference*>(&srs)),
                       nullptr, &count, &confidence);
    std::string id;
    int exact = 0;
    for (int k = 0; k < count; ++k)
        if (confidence[k] == 100 && ++exact == 1)
            id = authorityOf(*OGRSpatialReference::FromHandle(matches[k]));
    OSRFreeSRSArray(matches);
    CPLFree(confidence);
    return exact == 1 ? id : std::string();
}

} // namespace

std::string srsIdentifier(const OGRSpatialReference& srs) {
    GdalErrorScope quiet;
    if (srs.IsEmpty())
        return {};
    if (auto id = authorityOf(srs); !id.empty())
        return id;
    std::unique_ptr<OGRSpatialReference> copy(srs.Clone());
    if (copy->AutoIdentifyEPSG() == OGRERR_NONE)
        if (auto id = authorityOf(*copy); !id.empty())
            return id;
    if (auto id = exactMatch(srs); !id.empty())
        return id;
    char* proj = nullptr;
    std::string out;
    if (srs.exportToProj4(&proj) == OGRERR_NONE && proj)
        out = proj;
    CPLFree(proj);
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out;
}

std::string srsWkt(const OGRSpatialReference& srs) {
    GdalErrorScope quiet;
    if (srs.IsEmpty())
        return {};
    char* wkt = nullptr;
    const char* options[] = {"FORMAT=WKT2_2019", nullptr};
    std::string out;
    if (srs.exportToWkt(&wkt, options) == OGRERR_NONE && wkt)
        out = wkt;
    CPLFree(wkt);
    return out;
}

SrsText readPrjFile(const std::filesystem::path& prj) {
    ensureGdalRegistered();
    std::ifstream in(prj, std::ios::binary);
    if (!in)
        throw IoError(prj.string() + ": cannot open the projection file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    OGRSpatialReference srs;
    GdalErrorScope errors;
    // ESRI .prj files hold ESRI WKT; SetFromUserInput also takes OGC WKT, PROJ and EPSG:n,
    // but never a URL or a file name out of a data file (no network, no file access).
    OGRErr err = srs.SetFromUserInput(text.c_str(),
                                      OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS_get());
    if (err != OGRERR_NONE) {
        char* lines[] = {text.data(), nullptr};
        err = srs.importFromESRI(lines);
    }
    if (err != OGRERR_NONE)
        throw ParseError(prj.string() + ": not a coordinate reference system GDAL can read" +
                         (errors.lastMessage().empty() ? "" : " (" + errors.lastMessage() + ")"));
    return {srsIdentifier(srs), srsWkt(srs)};
}

} // namespace strata::io::detail
