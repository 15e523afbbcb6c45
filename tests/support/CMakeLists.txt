# Deterministic synthetic models, GeoTOP-layout files and temporary folders shared by tests
# and benchmarks.
add_library(strata_test_support STATIC SyntheticModel.cpp TempDir.cpp GeotopFile.cpp RunCommand.cpp)
target_include_directories(strata_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(strata_test_support PUBLIC strata::core PRIVATE OpenMP::OpenMP_CXX netCDF::netcdf)

# Regenerates samples/ (committed; run by hand after changing the generator):
#   build/release/tests/support/make_samples samples
add_executable(make_samples make_samples.cpp)
target_link_libraries(make_samples PRIVATE strata_test_support)
