# io/image tests: PNGs read back through OpenImageIO (linked directly to decode them).
strata_add_gtest(io_image_tests
  SOURCES
    MaterialPngTest.cpp
    MaterialPngScaleTest.cpp
  LIBS strata::io_image PkgConfig::OpenImageIO)
