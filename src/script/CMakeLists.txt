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
    IoFunctions.cpp
    StandardFunctions.cpp
  PUBLIC_DEPS strata::core strata::field strata::algebra
  PRIVATE_DEPS strata::io strata::io_field strata::io_image strata::io_raster strata::io_netcdf
    OpenMP::OpenMP_CXX)
