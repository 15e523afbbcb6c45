# The map-algebra command language: parser, checker, interpreter, function bindings.
# One source per line.
strata_add_layer(script
  SOURCES
    Lexer.cpp
    Parser.cpp
    Value.cpp
    Registry.cpp
    Checker.cpp
    Interpreter.cpp
    Rule.cpp
    ArgHelpers.cpp
    CoreFunctions.cpp
    LocalFunctions.cpp
    ZonalFunctions.cpp
    TransformFunctions.cpp
    FocalFunctions.cpp
    SubsetFunctions.cpp
    StandardFunctions.cpp
  PUBLIC_DEPS strata::core strata::field strata::algebra
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
