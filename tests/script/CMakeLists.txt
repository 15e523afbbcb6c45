# One source per line.
strata_add_gtest(script_tests
  SOURCES
    ParserTest.cpp
    CheckerTest.cpp
    InterpreterTest.cpp
    DocsTest.cpp
  LIBS strata::script)
target_compile_definitions(script_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
