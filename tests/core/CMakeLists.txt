strata_add_gtest(core_tests
  SOURCES
    Grid2DTest.cpp
    StackGridTest.cpp
    StackBuilderTest.cpp
    CanonicalizeTest.cpp
    VoxelConversionTest.cpp
    ExtremeCasesTest.cpp
    GridSamplingTest.cpp
    StackUploadTest.cpp
  LIBS strata::core)
