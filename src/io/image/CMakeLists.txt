# io/image: PNG images of categorical rasters (slices, sections) with legends. The only layer
# that sees OpenImageIO.
# pkg-config, not OpenImageIO's CMake config: Debian 12's config names the tools of
# openimageio-tools (/usr/bin/iconvert, ...) and fails without that package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
strata_add_layer(io_image
  SOURCES
    MaterialPng.cpp
    Palette.cpp
    PngCanvas.cpp
    PreviewPng.cpp
    ImageRead.cpp
  PUBLIC_DEPS strata::core strata::field
  PRIVATE_DEPS PkgConfig::OpenImageIO)
