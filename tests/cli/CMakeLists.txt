# The strata executable driven as a user would, through the shell, on real files.
strata_add_gtest(cli_tests SOURCES CliTest.cpp CliBadInputTest.cpp CliGmlTest.cpp CliBoreholeTest.cpp
  CliBoreholeQuirksTest.cpp CliColumnsTest.cpp CliCalcTest.cpp CliRenderTest.cpp
  CliKilledWriterTest.cpp CliCrashGuardTest.cpp CliCalcCrashTest.cpp CliDamageTest.cpp
  CliQuadStackTest.cpp CliCalcSubsetOracleTest.cpp CliCalcFocalOracleTest.cpp CliPaletteTest.cpp
  LIBS strata::io_netcdf strata::io_voxel strata_cli CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE
  STRATA_EXE="$<TARGET_FILE:strata>" STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests strata)
