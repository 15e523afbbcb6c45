# io/common: helpers shared by the NetCDF-based readers and writers (private to io).
strata_add_layer(io_common SOURCES common/NetcdfFile.cpp common/NetcdfText.cpp common/InputLimits.cpp common/CfCrs.cpp
  common/CfAxis.cpp common/ClassicHeader.cpp
  PUBLIC_DEPS strata::core netCDF::netcdf
  PRIVATE_DEPS strata::srs)
# io/common XML input: libxml2 with DTDs, entities and the network off, shared by io/gml and the
# BRO XML borehole reader; its headers do not include libxml2.
strata_add_layer(io_xml SOURCES common/Libxml.cpp common/XmlIn.cpp common/XmlLocation.cpp
  PRIVATE_DEPS LibXml2::LibXml2)
add_subdirectory(netcdf)
add_subdirectory(voxel)
add_subdirectory(gml)
add_subdirectory(vtk)
add_subdirectory(borehole)
add_subdirectory(raster)
add_subdirectory(image)
add_subdirectory(field)
# io: the one table of model formats (name, extensions, detection, read, write) over every io
# sub-library, used by the CLI commands and by calc's load/save.
strata_add_layer(io
  SOURCES ModelFormats.cpp ModelFormatsRead.cpp ModelFormatsWrite.cpp
  PUBLIC_DEPS strata::core strata::io_gml strata::io_voxel
  PRIVATE_DEPS strata::io_netcdf strata::io_vtk strata::io_borehole)
