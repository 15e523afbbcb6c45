# quadstack: gstacks, *-intervals, partial gstacks, construction, the heightfield codec and
# sampling (thesis chapter 5). One source per line: parts land from several branches.
strata_add_layer(quadstack
  SOURCES
    HeightfieldCodec.cpp
    GstackMatching.cpp
    QuadStack.cpp
    Build.cpp
    Sampling.cpp
    RayBounds.cpp
    QuadStackUpload.cpp
    RayBoundsBytes.cpp
  PUBLIC_DEPS strata::core
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
