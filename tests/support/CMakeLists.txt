# Deterministic synthetic models and temporary folders shared by tests and benchmarks.
add_library(strata_test_support STATIC SyntheticModel.cpp TempDir.cpp)
target_include_directories(strata_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(strata_test_support PUBLIC strata::core PRIVATE OpenMP::OpenMP_CXX)
