# One source per line: operators land from several branches.
strata_add_gtest(algebra_tests
  SOURCES
    AlgebraOracle.cpp
    CongruenceTest.cpp
    DistanceTest.cpp
    FloodTest.cpp
    GeneralizeTest.cpp
    GeobodyTest.cpp
    GeometricTransformTest.cpp
    MaterialRefTest.cpp
    NonCanonicalInputTest.cpp
    NormalsTest.cpp
    ObjectOpsTest.cpp
    OverlayTest.cpp
    PropertyOpsTest.cpp
    ReclassTest.cpp
    SubsetClipTest.cpp
    SubsetSectionTest.cpp
    SubsetSliceSurfaceTest.cpp
    SubsetThreadsTest.cpp
    ZonalTest.cpp
  LIBS strata::algebra OpenMP::OpenMP_CXX)
