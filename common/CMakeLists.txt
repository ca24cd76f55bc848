# dembench::common — the suite's shared types: errors, case files, the
# trajectory format, the Engine interface, the run plan, process launching
# and the one matplotlib launcher (plotting.hpp).
add_library(dembench_common
  src/error.cpp
  src/case_math.cpp
  src/toml_reader.cpp
  src/case_parse.cpp
  src/case_validate.cpp
  src/case_derived.cpp
  src/campaign.cpp
  src/sha256.cpp
  src/hdf5_util.cpp
  src/trajectory_types.cpp
  src/trajectory_writer.cpp
  src/trajectory_xdmf.cpp
  src/trajectory_reader.cpp
  src/trajectory_reader_frames.cpp
  src/collision_state.cpp
  src/subprocess.cpp
  src/external_probe.cpp
  src/capabilities.cpp
  src/run_plan.cpp
  src/run_plan_shear.cpp
  src/adapter_support.cpp
  src/output_file.cpp
  src/machine_load.cpp
  src/series_checks.cpp
  src/state_match.cpp
  src/plotting.cpp
)
add_library(dembench::common ALIAS dembench_common)
# dembench/version.hpp: the version of project() in the top CMakeLists.txt.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
  ${PROJECT_BINARY_DIR}/generated/include/dembench/version.hpp @ONLY)
target_include_directories(dembench_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
target_include_directories(dembench_common SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(dembench_common
  PUBLIC Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus
  PRIVATE OpenSSL::Crypto ${HDF5_C_LIBRARIES})
target_compile_definitions(dembench_common PRIVATE ${HDF5_DEFINITIONS})
dembench_set_warnings(dembench_common)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(common_tests unit
    SOURCES
      tests/test_case_files.cpp
      tests/test_case_invalid.cpp
      tests/test_case_early_stop.cpp
      tests/test_case_derived.cpp
      tests/test_campaign.cpp
      tests/test_trajectory.cpp
      tests/test_trajectory_sampling.cpp
      tests/test_subprocess.cpp
      tests/test_schema_defaults.cpp
      tests/test_hostile_strings.cpp
      tests/test_trajectory_hostile.cpp
      tests/test_trajectory_xdmf.cpp
    LIBS dembench::common ${HDF5_C_LIBRARIES})
  target_include_directories(common_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  # Result files and state checks (issue #17 items 1, 3, 5, 9).
  dembench_add_test(output_file_tests unit
    SOURCES tests/test_output_file.cpp tests/test_state_match.cpp
    LIBS dembench::common ${HDF5_C_LIBRARIES})
  # The run plan and the capability check (issue #15): no engine needed.
  dembench_add_test(run_plan_tests unit
    SOURCES tests/test_run_plan.cpp
    LIBS dembench::common)
endif()
