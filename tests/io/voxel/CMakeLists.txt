strata_add_gtest(io_voxel_tests
  SOURCES VoxelTestFiles.cpp VoxelNetcdfReadTest.cpp VoxelNetcdfWriteTest.cpp
          VoxelNetcdfErrorTest.cpp VoxelNetcdfReliabilityTest.cpp LegendCsvTest.cpp RawVoxelsTest.cpp VoxelGeoreferenceTest.cpp
  LIBS strata::io_voxel netCDF::netcdf)
