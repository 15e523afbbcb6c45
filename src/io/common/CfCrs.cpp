#include "io/common/CfCrs.hpp"

#include "strata/srs/CfGridMapping.hpp"

#include <optional>

namespace strata::io {

namespace {
std::optional<srs::CfGridMapping> mappingOf(const std::string& id) {
    if (id.empty())
        return std::nullopt;
    try {
        return srs::cfGridMapping(srs::Srs::parse(id));
    } catch (const std::exception&) {
        return std::nullopt; // an identifier Strata only carries (another authority, a typo)
    }
}
} // namespace

CfHorizontalAxes cfHorizontalAxes(const std::string& srs) {
    CfHorizontalAxes axes;
    if (auto m = mappingOf(srs))
        axes = {m->xStandardName, m->yStandardName, m->xUnits, m->yUnits};
    return axes;
}

bool putCfGridMapping(const NetcdfFile& file, int var, const std::string& srs) {
    auto m = mappingOf(srs);
    if (!m)
        return false;
    auto text = [&](const char* name, const std::string& value) {
        file.check(nc_put_att_text(file.id(), var, name, value.size(), value.c_str()),
                   std::string("cannot write attribute ") + name);
    };
    text("grid_mapping_name", m->gridMappingName);
    for (const auto& p : m->parameters)
        file.check(nc_put_att_double(file.id(), var, p.name.c_str(), NC_DOUBLE, p.values.size(),
                                     p.values.data()),
                   "cannot write attribute " + p.name);
    text("crs_wkt", m->crsWkt);
    return true;
}

} // namespace strata::io
