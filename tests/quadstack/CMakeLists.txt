# One source per line: parts land from several branches.
strata_add_gtest(quadstack_tests
  SOURCES
    HeightfieldCodecTest.cpp
    GstackMatchingTest.cpp
    QuadStackTest.cpp
    RayBoundsTest.cpp
    RayBoundsBytesTest.cpp
  LIBS strata::quadstack strata::io OpenMP::OpenMP_CXX)
target_compile_definitions(quadstack_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
