# The commands live in a library so tests could drive them in process; main.cpp is tiny.
add_library(strata_cli STATIC
  Cli.cpp ColumnsOption.cpp CrashGuard.cpp ModelFiles.cpp ModelInput.cpp PointsCsv.cpp TerminalProgress.cpp
  ConvertCommand.cpp InfoCommand.cpp SampleCommand.cpp ValidateCommand.cpp BoreholeModel.cpp
  DemSurface.cpp ReadNotes.cpp CalcCommand.cpp RenderArgs.cpp RenderCommand.cpp RenderReport.cpp VectorInput.cpp
  QuadStackCommand.cpp QuadStackSummary.cpp)
target_include_directories(strata_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_cli PUBLIC strata::options strata::core strata::field
  strata::io strata::io_netcdf strata::io_voxel strata::io_vtk strata::io_gml strata::io_borehole strata::io_raster
  strata::model strata::srs strata::script_io strata::algebra strata::render strata::io_image strata::srs PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(strata main.cpp)
target_link_libraries(strata PRIVATE strata_cli)
# Under the sanitizers the tool's own code (argument handling and printing; the work is in the
# libraries, which keep -O1) is built at -O0: CLI11 is header-only, and its instantiations cost
# 22 s per file at -O1 with ASan + UBSan, 10 s at -O0. Appended, so it wins over the build type's.
if(STRATA_SANITIZE)
  target_compile_options(strata_cli PRIVATE -O0)
endif()
