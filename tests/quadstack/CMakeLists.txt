# One source per line: parts land from several branches.
strata_add_gtest(quadstack_tests
  SOURCES
    HeightfieldCodecTest.cpp
    GstackMatchingTest.cpp
    QuadStackTest.cpp
  LIBS strata::quadstack OpenMP::OpenMP_CXX)
