# io/field: writers of the map-algebra field types (material and scalar rasters, point fields,
# zone tables) as CSV and NetCDF-4 / CF.
strata_add_layer(io_field
  SOURCES
    CsvOut.cpp
    FieldNetcdf.cpp
    MaterialRasterWrite.cpp
    PointFieldWrite.cpp
    ScalarRasterWrite.cpp
    ZoneTableWrite.cpp
  PUBLIC_DEPS strata::core strata::field
  PRIVATE_DEPS strata::io_common strata::io_netcdf)
