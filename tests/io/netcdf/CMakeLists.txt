# Stack and QuadStack NetCDF round trips, ncdump interoperability and forged-input tests (real
# files). netCDF::netcdf is linked directly because the tests forge bad files with the C API.
strata_add_gtest(io_netcdf_tests
  SOURCES
    StackNetcdfTest.cpp
    StackNetcdfBadInputTest.cpp
    StackNetcdfReliabilityTest.cpp
    QuadStackNetcdfTest.cpp
    WriteProgressTest.cpp
  LIBS strata::io_netcdf strata::quadstack netCDF::netcdf)
