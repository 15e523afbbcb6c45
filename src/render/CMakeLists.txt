# render: preview images. The CPU reference renderer and the OpenGL ray caster, off screen
# through OSMesa (Mesa's llvmpipe). The only layer that sees OSMesa/GL; GLM for the camera.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET GLOBAL osmesa)
find_package(glm CONFIG REQUIRED)
strata_add_layer(render
  SOURCES
    Camera.cpp
    Scene.cpp
    CpuTraversal.cpp
    CpuShading.cpp
    ImageCompare.cpp
    GlShaders.cpp
    GlRenderer.cpp
    DrapeFile.cpp
    VectorRaster.cpp
  PUBLIC_DEPS strata::core strata::quadstack glm::glm
  PRIVATE_DEPS strata::io_image strata::io_raster PkgConfig::OSMesa OpenMP::OpenMP_CXX)
