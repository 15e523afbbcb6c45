# One source per line: operators land from several branches.
strata_add_gtest(algebra_tests
  SOURCES
    AlgebraOracle.cpp
    GeobodyTest.cpp
    MaterialRefTest.cpp
    NormalsTest.cpp
    FloodTest.cpp
    GeneralizeTest.cpp
    GeometricTransformTest.cpp
    ZonalTest.cpp
    DistanceTest.cpp
    SubsetClipTest.cpp
    SubsetSectionTest.cpp
    SubsetSliceSurfaceTest.cpp
    SubsetThreadsTest.cpp
    NonCanonicalInputTest.cpp
    ObjectOpsTest.cpp
    OverlayTest.cpp
    PropertyOpsTest.cpp
    ReclassTest.cpp
  LIBS strata::algebra OpenMP::OpenMP_CXX)
