# io/netcdf: the stack NetCDF-4 / CF format (contiguous ragged array of intervals) and
# QuadStack files (the same root-group header, the quadtree parts in groups).
strata_add_layer(io_netcdf
  SOURCES
    StackNetcdfWriter.cpp
    StackNetcdfReader.cpp
    StackNetcdfLayout.cpp
    StackNetcdfHeader.cpp
    NcGroupReader.cpp
    NcGroupWriter.cpp
    QuadStackNetcdfCodec.cpp
    QuadStackNetcdfWriter.cpp
    QuadStackNetcdfReader.cpp
  PUBLIC_DEPS strata::core strata::quadstack
  PRIVATE_DEPS strata::io_common)
