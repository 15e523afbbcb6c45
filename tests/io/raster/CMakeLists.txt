# io/raster tests: the real Olinda DEM / Landsat GeoTIFFs of ../shared/data/real, synthetic
# GeoTIFFs (GDAL API) and NetCDF files (C API), ESRI ASCII grids, sampling. GDAL and netCDF
# are linked directly because the tests forge input files with them.
set(STRATA_REAL_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH
    "Folder of the real test data sets (tests fail clearly when it is missing)")
strata_add_gtest(io_raster_tests
  SOURCES RasterGdalTest.cpp AsciiGridTest.cpp
    GeoTiffWriterTest.cpp
  LIBS strata::io_raster GDAL::GDAL netCDF::netcdf)
target_compile_definitions(io_raster_tests PRIVATE STRATA_REAL_DATA_DIR="${STRATA_REAL_DATA_DIR}")
