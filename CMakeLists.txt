cmake_minimum_required(VERSION 3.25)
project(Strata VERSION 0.1.0 LANGUAGES CXX)

# Options, dependencies and subdirectories only; sources are listed in each layer's folder.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRATA_WERROR "Treat compiler warnings as errors" OFF)
option(STRATA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRATA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STRATA_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_program(STRATA_CCACHE ccache)
if(STRATA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${STRATA_CCACHE})
endif()

include(cmake/StrataOptions.cmake)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(netCDF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(GDAL CONFIG REQUIRED)
# Debian ships GeographicLib's find module outside CMake's default module path.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

add_subdirectory(src)
add_subdirectory(tools)

if(STRATA_BUILD_TESTS OR STRATA_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(STRATA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(STRATA_BUILD_BENCH AND NOT STRATA_SANITIZE)
  find_package(benchmark REQUIRED)
  # Built by bench/run.sh (by target name), not by every build: tools/test.sh must fit CI.
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()
