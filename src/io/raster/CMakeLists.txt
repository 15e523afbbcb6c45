# io/raster: georeferenced single-band rasters (GeoTIFF and anything GDAL opens, ESRI ASCII
# grids, NetCDF variables) as float64 grids, and sampling. Only this layer sees GDAL.
strata_add_layer(io_raster
  SOURCES GdalSupport.cpp GdalRaster.cpp AsciiGrid.cpp Raster.cpp
    GeoTiffWriter.cpp
  PUBLIC_DEPS strata::core strata::field
  PRIVATE_DEPS GDAL::GDAL strata::io_common)
