strata_add_gtest(util_tests
  SOURCES TextTest.cpp CsvReaderTest.cpp
  LIBS strata::util)
