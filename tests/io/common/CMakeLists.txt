# io/common: the CF axis rules shared by the voxel and layer-model readers, checked through
# both readers on the same files.
strata_add_gtest(io_common_tests
  SOURCES CfAxisTest.cpp
  LIBS strata::io_borehole strata::io_voxel netCDF::netcdf)
# io: the format table (strata/io/ModelFormats.hpp) over every reader and writer.
strata_add_gtest(io_formats_tests
  SOURCES ModelFormatsTest.cpp
  LIBS strata::io strata::io_netcdf)
