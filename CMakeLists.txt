cmake_minimum_required(VERSION 3.25)
project(dembench VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Verification and benchmark suite for granular DEM engines")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DEMBENCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DEMBENCH_BUILD_BENCH "Build the Google Benchmark kernels" ON)
option(DEMBENCH_WERROR "Treat warnings as errors (CI)" OFF)
option(DEMBENCH_FUZZ "Build the libFuzzer targets (clang; the asan preset)" OFF)
# A test build only: reference_dem adds a deliberate O(N^1.5) cost to every
# force evaluation, to show that the CI scaling gate trips (bench/README.md).
option(DEMBENCH_INJECT_SCALING_REGRESSION "Slow reference_dem down as N^1.5 (to test the scaling gate)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(dembench_warnings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

if(DEMBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(DEMBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Paths the tests and the CLI need at run time (cases, criteria, scripts).
set(DEMBENCH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(reference_dem)
add_subdirectory(common)
add_subdirectory(adapters)
add_subdirectory(validation)
add_subdirectory(verification)
add_subdirectory(app)
if(DEMBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEMBENCH_FUZZ)
  add_subdirectory(common/fuzz)
  add_subdirectory(validation/fuzz)
endif()

# cmake --install: the CLI, libraries, headers, data and dembenchConfig.cmake.
include(dembench_install)
