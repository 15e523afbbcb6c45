# One source per line.
strata_add_gtest(script_tests
  SOURCES
    ParserTest.cpp
    CheckerTest.cpp
    InterpreterTest.cpp
    DocsTest.cpp
    RuleTest.cpp
    BindingsTest.cpp
    ReadScopeTest.cpp
    ../algebra/AlgebraOracle.cpp
  LIBS strata::script_io OpenMP::OpenMP_CXX)
target_compile_definitions(script_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
