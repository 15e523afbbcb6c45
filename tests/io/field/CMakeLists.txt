# io/field tests: CSV read back with the project's RFC 4180 reader, NetCDF with the netCDF C API
# and the ncdump program.
strata_add_gtest(io_field_tests
  SOURCES
    FieldCsvTest.cpp
    FieldNetcdfTest.cpp
  LIBS strata::io_field strata::util netCDF::netcdf)
