strata_add_gtest(algebra_tests
  SOURCES MaterialRefTest.cpp
  LIBS strata::algebra)
