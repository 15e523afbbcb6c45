// Zone tables as CSV.

#include "strata/io/field/ZoneTableWrite.hpp"

#include "io/field/CsvOut.hpp"

namespace strata::io {

void writeZoneTableCsv(const field::ZoneTable& table, const std::filesystem::path& path) {
    detail::CsvOut out(path);
    out.header("zone,code,percent,volume_m3,zone_volume_m3");
    for (const auto& row : table.rows) {
        out.text(row.zone);
        out.text(row.code);
        out.number(row.percent);
        out.number(row.volumeM3);
        out.number(row.zoneVolumeM3);
        out.endRecord();
    }
    out.commit();
}

} // namespace strata::io
