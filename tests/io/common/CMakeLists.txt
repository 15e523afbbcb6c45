# io/common: the CF axis rules shared by the voxel and layer-model readers, checked through
# both readers on the same files.
strata_add_gtest(io_common_tests
  SOURCES CfAxisTest.cpp
  LIBS strata::io_borehole strata::io_voxel netCDF::netcdf)
