# Compiler flags shared by every Strata target (warnings, sanitizers).
add_library(strata_options INTERFACE)
add_library(strata::options ALIAS strata_options)
target_compile_options(strata_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(strata_options INTERFACE -Wno-restrict)
endif()
if(STRATA_WERROR)
  target_compile_options(strata_options INTERFACE -Werror)
endif()
if(STRATA_SANITIZE)
  target_compile_options(strata_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(strata_options INTERFACE -fsanitize=address,undefined)
  # GCC's flow analysis through the sanitizers' instrumentation reports uninitialised reads
  # that are not there (copies of std::optional<std::string> at -O1); Release keeps the check.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(strata_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

# strata_add_layer(NAME SOURCES ... DEPS ...): one static library per layer, aliased strata::NAME.
function(strata_add_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(strata_${name} STATIC ${L_SOURCES})
  add_library(strata::${name} ALIAS strata_${name})
  target_include_directories(strata_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(strata_${name} PUBLIC strata::options ${L_PUBLIC_DEPS} PRIVATE ${L_PRIVATE_DEPS})
endfunction()
