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
    SubsetClip.cpp
    SubsetSection.cpp
    SubsetSlice.cpp
    SubsetSurface.cpp
    ObjectOps.cpp
    Overlay.cpp
    PropertyOps.cpp
    Reclass.cpp
    Relabel.cpp
    Congruence.cpp
  PUBLIC_DEPS strata::core strata::field strata::srs
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
