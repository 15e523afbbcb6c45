// ETRS89 (EPSG:4258, EPSG:4937, EPSG:25828-25838) converted as WGS 84 (the null
// transformation EPSG:1149, about 1 m): positions against PROJ through gdaltransform.

#include "strata/srs/Transform.hpp"

#include <gtest/gtest.h>

namespace strata::srs {
namespace {

TEST(Etrs89Test, geographicAndUtmAgreeWithProj) {
    // echo "5.1 52.1" | gdaltransform -s_srs EPSG:4258 -t_srs EPSG:25831 / EPSG:28992
    // (GDAL 3.6, PROJ 9.1, Debian 12, no correction grids). PROJ's ETRS89 -> Amersfoort
    // goes another way than WGS 84 -> Amersfoort and lands 1.1 mm from it.
    const Coord3 p{52.1, 5.1, 0.0}; // lat, lon: EPSG:4258's axis order
    const auto utm = Transform(Srs::epsg(4258), Srs::epsg(25831)).apply(p);
    EXPECT_NEAR(utm.x, 643836.811386575, 1e-3);
    EXPECT_NEAR(utm.y, 5774240.98627049, 1e-3);
    const auto rd = Transform(Srs::epsg(4258), Srs::epsg(28992)).apply(p);
    EXPECT_NEAR(rd.x, 135321.218325597, 3e-3);
    EXPECT_NEAR(rd.y, 456900.429266561, 3e-3);
    // ETRS89 / UTM 31N back to WGS 84 and the 3-D ETRS89: the same point.
    const auto back = Transform(Srs::epsg(25831), Srs::epsg(4326)).apply(utm);
    EXPECT_NEAR(back.x, 52.1, 1e-9);
    EXPECT_NEAR(back.y, 5.1, 1e-9);
    const auto h = Transform(Srs::epsg(4937), Srs::epsg(4979)).apply({52.1, 5.1, 43.0});
    EXPECT_NEAR(h.z, 43.0, 1e-9);
}

} // namespace
} // namespace strata::srs
