strata_add_gtest(io_vtk_tests SOURCES VtuWriterTest.cpp LIBS strata::io_vtk)
