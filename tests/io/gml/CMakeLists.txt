# SBRT-GML: round trips in both encodings, xmllint and the schema step against the offline OGC
# schemas in ../shared, bad and hostile input, the thesis figure 4.7 dialect, NetCDF and voxel
# round trips (real files throughout).
strata_add_gtest(io_gml_tests
  SOURCES GmlRoundTripTest.cpp GmlSchemaTest.cpp GmlBadInputTest.cpp GmlHostileInputTest.cpp
    GmlThesisTest.cpp GmlInteropTest.cpp
  LIBS strata::io_gml strata::io_netcdf)
target_compile_definitions(io_gml_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# libFuzzer target for the reader (clang only); see tests/fuzz/CMakeLists.txt.
option(STRATA_FUZZ "Build the libFuzzer target of the GML reader (needs clang)" OFF)
if(STRATA_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_BINARY_DIR}/tests/fuzz)
endif()
