strata_add_gtest(field_tests SOURCES HyperfieldTest.cpp LIBS strata::field)
