# One source per line: operators land from several branches.
strata_add_layer(algebra
  SOURCES
    MaterialRef.cpp
    Congruence.cpp
  PUBLIC_DEPS strata::core strata::field strata::srs
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
