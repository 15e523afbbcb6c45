# The map-algebra command language: parser, checker, interpreter, compiled rules and the
# operator bindings; it needs no file format, so the parser fuzz target links only this.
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
    OperatorFunctions.cpp
  PUBLIC_DEPS strata::core strata::field strata::algebra
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
# load and save through io's format table and the field writers; standardFunctions().
strata_add_layer(script_io
  SOURCES
    IoFunctions.cpp
    StandardFunctions.cpp
  PUBLIC_DEPS strata::script
  PRIVATE_DEPS strata::io strata::io_field strata::io_image strata::io_raster strata::io_netcdf)
