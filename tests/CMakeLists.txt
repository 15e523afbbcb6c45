include(GoogleTest)

# strata_add_gtest(NAME SOURCES ... LIBS ...): one gtest binary, its tests registered with ctest.
function(strata_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} strata_test_support GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "STRATA_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endfunction()

add_subdirectory(util)
add_subdirectory(core)
add_subdirectory(field)
add_subdirectory(io/netcdf)
add_subdirectory(io/voxel)
add_subdirectory(io/gml)
add_subdirectory(io/vtk)
add_subdirectory(io/borehole)
add_subdirectory(io/raster)
add_subdirectory(srs)
add_subdirectory(model)
add_subdirectory(cli)
