strata_add_gtest(util_tests
  SOURCES TextTest.cpp
  LIBS strata::util)
