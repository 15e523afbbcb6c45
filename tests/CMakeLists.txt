include(GoogleTest)

# strata_add_gtest(NAME SOURCES ... LIBS ...): one gtest binary, its tests registered with ctest.
function(strata_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} strata_test_support GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  # The work is in the libraries, which keep their optimisation; test sources are assertions
  # and file set-up, and optimising them under ASan took most of the sanitizer build's time
  # (a CLI test source: 61 s at -O2, 19 s at -O0). Appended, so it wins over the build type's.
  if(STRATA_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)
  else()
    target_compile_options(${name} PRIVATE -O1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "STRATA_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endfunction()

add_subdirectory(util)
add_subdirectory(core)
add_subdirectory(quadstack)
add_subdirectory(field)
add_subdirectory(io/netcdf)
add_subdirectory(io/voxel)
add_subdirectory(io/gml)
add_subdirectory(io/vtk)
add_subdirectory(io/borehole)
add_subdirectory(io/raster)
add_subdirectory(io/common)
add_subdirectory(srs)
add_subdirectory(model)
add_subdirectory(algebra)
add_subdirectory(script)
add_subdirectory(cli)
add_subdirectory(io/image)
add_subdirectory(io/field)
add_subdirectory(render)
