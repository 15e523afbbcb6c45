strata_add_layer(core
  SOURCES Grid2D.cpp MaterialTable.cpp OffsetArray.cpp StackGrid.cpp StackSampling.cpp
          StackGridBuilder.cpp StackBuilder.cpp Canonicalize.cpp VoxelVolume.cpp StackEncoding.cpp
          SlabStackEncoder.cpp VoxelRasterize.cpp StackUpload.cpp GridSampling.cpp
  PUBLIC_DEPS strata::util
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
