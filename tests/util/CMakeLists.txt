strata_add_gtest(util_tests
  SOURCES TextTest.cpp CsvReaderTest.cpp AtomicFileTest.cpp
  LIBS strata::util)
