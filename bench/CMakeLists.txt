# Google Benchmark kernels of reference_dem: contact kernel, neighbour rebuild
# and full step on compacted, sheared shear-cell states of 1e3..1e5 particles.
add_executable(dembench_bench_kernels bench_kernels.cpp)
target_link_libraries(dembench_bench_kernels PRIVATE reference_dem::reference_dem
  benchmark::benchmark benchmark::benchmark_main)
dembench_set_warnings(dembench_bench_kernels)
