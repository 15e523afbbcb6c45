# Benchmarks (Google Benchmark, JSON with --benchmark_format=json); each compares with the
# simplest baseline in the same run. bench/run.sh builds and runs them all.
add_library(strata_bench_support STATIC NaiveStacks.cpp Datasets.cpp)
target_include_directories(strata_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_bench_support PUBLIC strata::core strata_test_support)

add_executable(bench_build BuildBench.cpp)
target_link_libraries(bench_build PRIVATE strata_bench_support benchmark::benchmark)

# The parallel stack builder: canonicalize and voxels -> stacks on dataset B at 1 and 2 threads.
add_executable(bench_stack_builder StackBuilderBench.cpp)
target_link_libraries(bench_stack_builder PRIVATE strata_bench_support benchmark::benchmark
  OpenMP::OpenMP_CXX)

add_executable(bench_sample SampleBench.cpp)
target_link_libraries(bench_sample PRIVATE strata_bench_support benchmark::benchmark)

add_executable(bench_files FileSizeBench.cpp)
target_link_libraries(bench_files PRIVATE strata_bench_support strata::io_netcdf strata::io_voxel
  benchmark::benchmark)

# Interpolators (model layer): error against run time; --export feeds gdal_grid_compare.sh.
add_executable(bench_interpolation InterpolationBench.cpp InterpolationData.cpp
  InterpolationExport.cpp)
target_link_libraries(bench_interpolation PRIVATE strata_bench_support strata::model
  benchmark::benchmark OpenMP::OpenMP_CXX)
target_include_directories(bench_interpolation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_interpolation PRIVATE
  STRATA_REAL_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")

# SBRT-GML write/read throughput and bytes per interval, both encodings, against the stack NetCDF.
add_executable(bench_gml GmlBench.cpp)
target_link_libraries(bench_gml PRIVATE strata_bench_support strata::io_gml strata::io_netcdf
  benchmark::benchmark)

# Map algebra on stacks against the same operations as naive loops over the dense volume.
add_executable(bench_algebra AlgebraBench.cpp VoxelAlgebra.cpp)
target_link_libraries(bench_algebra PRIVATE strata_bench_support strata::algebra
  benchmark::benchmark OpenMP::OpenMP_CXX)

# strata calc's overhead on dataset B: parse + check, load, the operators and save timed apart
# through the library calls the command makes.
add_executable(bench_calc CalcOverheadBench.cpp)
target_link_libraries(bench_calc PRIVATE strata_bench_support strata::script_io strata::io_netcdf
  benchmark::benchmark OpenMP::OpenMP_CXX)

# strata render: MRays/s of the OSMesa renderer (exact, stepped) and the CPU reference at the
# thesis viewport on A, B, C and the sample, opaque and semi-transparent.
add_executable(bench_render RenderBench.cpp)
target_link_libraries(bench_render PRIVATE strata_bench_support strata::render strata::io
  benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# QuadStack against the SBR and the dense volume: bytes (memory, file, xz of the naive SBR),
# construction, sampling, gstack matching and the heightfield codec's block/quantum sweep.
add_executable(bench_quadstack QuadStackBench.cpp)
target_link_libraries(bench_quadstack PRIVATE strata_bench_support strata::quadstack strata::io
  strata::io_netcdf strata::render benchmark::benchmark)
target_compile_definitions(bench_quadstack PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
