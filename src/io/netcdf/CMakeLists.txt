# io/netcdf: the stack NetCDF-4 / CF format (contiguous ragged array of intervals).
strata_add_layer(io_netcdf
  SOURCES StackNetcdfWriter.cpp StackNetcdfReader.cpp StackNetcdfLayout.cpp
    StackNetcdfHeader.cpp NcGroupReader.cpp NcGroupWriter.cpp
  PUBLIC_DEPS strata::core
  PRIVATE_DEPS strata::io_common)
