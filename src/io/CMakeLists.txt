# io/common: helpers shared by the NetCDF-based readers and writers (private to io).
strata_add_layer(io_common SOURCES common/NetcdfFile.cpp common/InputLimits.cpp common/CfCrs.cpp
  common/CfAxis.cpp
  PUBLIC_DEPS strata::core netCDF::netcdf
  PRIVATE_DEPS strata::srs)
add_subdirectory(netcdf)
add_subdirectory(voxel)
add_subdirectory(gml)
add_subdirectory(vtk)
add_subdirectory(borehole)
add_subdirectory(raster)
