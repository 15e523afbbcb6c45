strata_add_layer(model
  SOURCES KdTree.cpp Variogram.cpp ScatterInterpolator.cpp DelaunayTriangulation.cpp StratColumn.cpp HolePicks.cpp
          TopSurface.cpp LayerData.cpp LayerCake.cpp CrossValidation.cpp
          CrossValidationFormat.cpp ModelWarning.cpp
  PUBLIC_DEPS strata::field
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
