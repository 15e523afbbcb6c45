# One source per line: operators land from several branches.
strata_add_gtest(algebra_tests
  SOURCES
    MaterialRefTest.cpp
    CongruenceTest.cpp
  LIBS strata::algebra)
