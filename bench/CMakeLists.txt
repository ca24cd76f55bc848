# Google Benchmark kernels of reference_dem: contact kernel, neighbour rebuild
# and full step on compacted, sheared shear-cell states of 1e3..8.5e5 particles.
add_executable(dembench_bench_kernels bench_kernels.cpp)
target_link_libraries(dembench_bench_kernels PRIVATE reference_dem::reference_dem
  benchmark::benchmark benchmark::benchmark_main)
dembench_set_warnings(dembench_bench_kernels)
if(DEMBENCH_BUILD_TESTS)
  # That every kernel benchmark still builds and runs (smallest size, a few
  # iterations); its timings are not judged here (the scaling gate does that).
  add_test(NAME bench.kernels_run
    COMMAND dembench_bench_kernels "--benchmark_filter=/1(/|$)" --benchmark_min_time=0.01)
  set_tests_properties(bench.kernels_run PROPERTIES LABELS unit TIMEOUT 300)
endif()
