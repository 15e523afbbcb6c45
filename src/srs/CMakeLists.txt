# Only this layer sees GeographicLib: it links privately and no public header includes it.
strata_add_layer(srs
  SOURCES Srs.cpp SrsCatalog.cpp Codec.cpp RdNew.cpp Transform.cpp CfGridMapping.cpp
  PUBLIC_DEPS strata::util
  PRIVATE_DEPS ${GeographicLib_LIBRARIES})
target_include_directories(strata_srs PRIVATE ${GeographicLib_INCLUDE_DIRS})
