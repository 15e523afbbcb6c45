strata_add_gtest(srs_tests
  SOURCES SrsTest.cpp SrsAxesTest.cpp UtmTest.cpp TransformTest.cpp
  LIBS strata::srs)
