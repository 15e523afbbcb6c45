strata_add_gtest(srs_tests
  SOURCES SrsTest.cpp SrsAxesTest.cpp UtmTest.cpp TransformTest.cpp CfGridMappingTest.cpp
          RdNewTest.cpp Etrs89Test.cpp
  LIBS strata::srs)
