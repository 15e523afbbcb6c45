# render tests: the CPU reference renderer, the OSMesa renderer against it, golden images.
strata_add_gtest(render_tests
  SOURCES
    RenderModels.cpp
    CpuRendererTest.cpp
    GlRendererTest.cpp
    GoldenImageTest.cpp
    DrapeTest.cpp
    VectorLayerTest.cpp
    QuadStackRenderTest.cpp
    GlQuadStackTest.cpp
  LIBS strata::render strata::quadstack strata::io_image strata::io strata::io_raster PkgConfig::OpenImageIO)
target_compile_definitions(render_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
