# One source per line: operators land from several branches.
strata_add_layer(algebra
  SOURCES
    MaterialRef.cpp
    Normals.cpp
    Flood.cpp
    Generalize.cpp
    GeometricTransform.cpp
    Reproject.cpp
    AlgebraDetail.cpp
    Zonal.cpp
    Distance.cpp
    MaterialDistanceIndex.cpp
  PUBLIC_DEPS strata::core strata::field strata::srs
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
