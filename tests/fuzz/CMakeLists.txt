# libFuzzer targets of the SBRT-GML reader and the borehole readers (AGS, CSV, BRO XML), added
# by tests/io/gml when STRATA_FUZZ=ON. Needs clang: configure a separate build with
# CXX=clang++ -DSTRATA_FUZZ=ON (and -DSTRATA_SANITIZE=ON for ASan/UBSan), build the targets
# gml_reader_fuzz, ags_reader_fuzz, csv_reader_fuzz, bro_reader_fuzz and run the ctest tests
# gml_fuzz_60s, ags_fuzz_10s, csv_fuzz_10s, bro_fuzz_10s: bounded fuzzing from the seed
# corpora here (corpus*/: valid and broken files written for these tests).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STRATA_FUZZ=ON needs clang (configure with CXX=clang++); this build uses "
                      "${CMAKE_CXX_COMPILER_ID}")
endif()
# Coverage feedback needs the code under test instrumented, not only the harness.
target_compile_options(strata_options INTERFACE -fsanitize=fuzzer-no-link)

add_executable(gml_reader_fuzz GmlReaderFuzz.cpp)
target_include_directories(gml_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gml_reader_fuzz PRIVATE strata::io_gml LibXml2::LibXml2)
target_link_options(gml_reader_fuzz PRIVATE -fsanitize=fuzzer)

# New inputs go to a corpus in the build tree; the checked-in seeds are only read.
set(STRATA_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(MAKE_DIRECTORY ${STRATA_FUZZ_WORK})
add_test(NAME gml_fuzz_60s
  COMMAND gml_reader_fuzz -max_total_time=60 -timeout=10 -rss_limit_mb=2048 -max_len=65536
    -dict=${CMAKE_CURRENT_SOURCE_DIR}/gml.dict ${STRATA_FUZZ_WORK}
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(gml_fuzz_60s PROPERTIES TIMEOUT 180)

# The borehole readers: AGS 4 / AGS 3, and the CSV record reader with the borehole CSV table.
add_executable(ags_reader_fuzz AgsReaderFuzz.cpp)
add_executable(csv_reader_fuzz CsvReaderFuzz.cpp)
foreach(reader ags csv)
  target_link_libraries(${reader}_reader_fuzz PRIVATE strata::io_borehole)
  target_link_options(${reader}_reader_fuzz PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${reader})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${reader}_fuzz_10s
    COMMAND ${reader}_reader_fuzz -max_total_time=10 -timeout=10 -rss_limit_mb=2048
      -max_len=16384 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus-${reader})
  set_tests_properties(${reader}_fuzz_10s PROPERTIES TIMEOUT 120)
endforeach()

# The BRO XML borehole reader, through its in-memory entry point.
add_executable(bro_reader_fuzz BroXmlFuzz.cpp)
target_include_directories(bro_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bro_reader_fuzz PRIVATE strata::io_borehole)
target_link_options(bro_reader_fuzz PRIVATE -fsanitize=fuzzer)
set(STRATA_BRO_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/corpus-bro)
file(MAKE_DIRECTORY ${STRATA_BRO_FUZZ_WORK})
add_test(NAME bro_fuzz_10s
  COMMAND bro_reader_fuzz -max_total_time=10 -timeout=10 -rss_limit_mb=2048 -max_len=65536
    -dict=${CMAKE_CURRENT_SOURCE_DIR}/bro.dict ${STRATA_BRO_FUZZ_WORK}
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus-bro)
set_tests_properties(bro_fuzz_10s PROPERTIES TIMEOUT 120)

# The map-algebra language: lexer, parser and checker (nothing runs; no file format linked).
add_executable(script_parser_fuzz ScriptParserFuzz.cpp)
target_include_directories(script_parser_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src/script)
target_link_libraries(script_parser_fuzz PRIVATE strata::script_lang)
target_link_options(script_parser_fuzz PRIVATE -fsanitize=fuzzer)
set(STRATA_SCRIPT_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/corpus-script)
file(MAKE_DIRECTORY ${STRATA_SCRIPT_FUZZ_WORK})
add_test(NAME script_fuzz_10s
  COMMAND script_parser_fuzz -max_total_time=10 -timeout=10 -rss_limit_mb=2048 -max_len=8192
    -dict=${CMAKE_CURRENT_SOURCE_DIR}/script.dict ${STRATA_SCRIPT_FUZZ_WORK}
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus-script)
set_tests_properties(script_fuzz_10s PROPERTIES TIMEOUT 120)

# The NetCDF readers (stack files, voxel models, QuadStacks) and the raw-voxel JSON sidecar, each input a
# file in /dev/shm opened by path (MemoryFile.hpp). 10 s each in tools/test.sh; tools/fuzz.sh runs one
# for long and merges what it finds into the checked-in corpus.
add_executable(stacknc_reader_fuzz StackNetcdfFuzz.cpp)
target_link_libraries(stacknc_reader_fuzz PRIVATE strata::io_netcdf)
add_executable(voxelnc_reader_fuzz VoxelNetcdfFuzz.cpp)
target_link_libraries(voxelnc_reader_fuzz PRIVATE strata::io_voxel)
add_executable(qsnc_reader_fuzz QuadStackNetcdfFuzz.cpp)
target_link_libraries(qsnc_reader_fuzz PRIVATE strata::io_netcdf)
add_executable(sidecar_reader_fuzz RawSidecarFuzz.cpp)
target_include_directories(sidecar_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sidecar_reader_fuzz PRIVATE strata::io_voxel)
# The stack and voxel readers once more on classic NetCDF only (CDF-1, CDF-2, CDF-5): the path
# of Strata's header walk and checks that libhdf5's crashes do not stop (StackNetcdfFuzz.cpp).
add_executable(stacknc_classic_reader_fuzz StackNetcdfFuzz.cpp)
target_link_libraries(stacknc_classic_reader_fuzz PRIVATE strata::io_netcdf)
add_executable(voxelnc_classic_reader_fuzz VoxelNetcdfFuzz.cpp)
target_link_libraries(voxelnc_classic_reader_fuzz PRIVATE strata::io_voxel)
foreach(reader stacknc_classic voxelnc_classic)
  target_compile_definitions(${reader}_reader_fuzz PRIVATE STRATA_FUZZ_CLASSIC_ONLY)
endforeach()
foreach(reader stacknc voxelnc qsnc sidecar stacknc_classic voxelnc_classic)
  target_link_options(${reader}_reader_fuzz PRIVATE -fsanitize=fuzzer)
  string(REPLACE "_" "-" corpus corpus-${reader}) # corpus-stacknc-classic
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${corpus})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${reader}_fuzz_10s
    COMMAND ${reader}_reader_fuzz -max_total_time=10 -timeout=10 -rss_limit_mb=2048
      -max_len=65536 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/${corpus})
  set_tests_properties(${reader}_fuzz_10s PROPERTIES TIMEOUT 120)
endforeach()
