# One source per line: operators land from several branches.
strata_add_gtest(algebra_tests
  SOURCES
    MaterialRefTest.cpp
    NormalsTest.cpp
    FloodTest.cpp
    GeneralizeTest.cpp
    GeometricTransformTest.cpp
    ZonalTest.cpp
    DistanceTest.cpp
  LIBS strata::algebra)
