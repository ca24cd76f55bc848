# libFuzzer targets of validation (issue #17): the criteria reader, and the
# structure-aware trajectory fuzzer that ends in the extractor.
# dembench_add_fuzzer is defined in common/fuzz/CMakeLists.txt.
dembench_add_fuzzer(fuzz_criteria SOURCES fuzz_criteria.cpp LIBS dembench::validation
  SEEDS ${PROJECT_SOURCE_DIR}/validation/criteria.toml)

# Its input is a FuzzedDataProvider stream, not a file format: no project file
# is a useful seed, so it starts from the empty input.
dembench_add_fuzzer(fuzz_extract_trajectory SOURCES fuzz_extract_trajectory.cpp
  LIBS dembench::validation ${HDF5_C_LIBRARIES})
target_include_directories(fuzz_extract_trajectory SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(fuzz_extract_trajectory PRIVATE ${HDF5_DEFINITIONS})
