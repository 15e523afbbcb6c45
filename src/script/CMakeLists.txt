# The map-algebra command language in three libraries, so each user links what it needs:
# script_lang (lexer, parser, values, registry, checker, interpreter: core and field only; the
# parser fuzz target links just this), script (compiled rules and the operator bindings:
# algebra) and script_io (load and save: io's format table and the field writers).
# One source per line.
strata_add_layer(script_lang
  SOURCES
    Lexer.cpp
    Parser.cpp
    Value.cpp
    Registry.cpp
    Checker.cpp
    Interpreter.cpp
    CoreFunctions.cpp
  PUBLIC_DEPS strata::core strata::field
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
strata_add_layer(script
  SOURCES
    Rule.cpp
    ArgHelpers.cpp
    LocalFunctions.cpp
    ZonalFunctions.cpp
    TransformFunctions.cpp
    FocalFunctions.cpp
    SubsetFunctions.cpp
    OperatorFunctions.cpp
  PUBLIC_DEPS strata::script_lang strata::algebra)
strata_add_layer(script_io
  SOURCES
    IoFunctions.cpp
    StandardFunctions.cpp
  PUBLIC_DEPS strata::script
  PRIVATE_DEPS strata::io strata::io_field strata::io_image strata::io_raster strata::io_netcdf)
