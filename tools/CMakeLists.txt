add_subdirectory(strata)
