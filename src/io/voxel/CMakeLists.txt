# io/voxel: dense voxel models as CF NetCDF (GeoTOP style) and raw volumes with a JSON sidecar.
strata_add_layer(io_voxel
  SOURCES VoxelVariable.cpp VoxelAxes.cpp VoxelMetadata.cpp LegendCsv.cpp VoxelNetcdfRead.cpp
          VoxelNetcdfWrite.cpp RawSidecar.cpp RawVoxels.cpp
  PUBLIC_DEPS strata::core
  PRIVATE_DEPS strata::io_common nlohmann_json::nlohmann_json)
