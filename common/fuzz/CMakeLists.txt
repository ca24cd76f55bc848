# libFuzzer targets of the readers in common (issue #17): the case reader, the
# campaign expander and the trajectory reader. Built with clang in the asan
# preset (DEMBENCH_FUZZ=ON), whose libraries carry -fsanitize=fuzzer-no-link;
# scripts/fuzz.sh runs them. Seeds are copied from the project's own files
# into ${CMAKE_BINARY_DIR}/fuzz_seeds/<target> by the <target>_seeds targets.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DEMBENCH_FUZZ needs clang (libFuzzer); configure with the asan preset.")
endif()

# A fuzzer, its seed directory, and a test (label fuzz) that runs it once
# over its seeds and its saved regression inputs (regressions/<target>/).
function(dembench_add_fuzzer target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;SEEDS" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  dembench_set_warnings(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/common/fuzz)
  target_compile_definitions(${target} PRIVATE DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${ARG_LIBS})
  set(seed_dir "${CMAKE_BINARY_DIR}/fuzz_seeds/${target}")
  # Without SEEDS the caller has defined ${target}_seeds (generated seeds).
  if(NOT TARGET ${target}_seeds)
    set(copy "")
    if(ARG_SEEDS)
      set(copy COMMAND ${CMAKE_COMMAND} -E copy ${ARG_SEEDS} ${seed_dir})
    endif()
    add_custom_target(${target}_seeds
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${seed_dir}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${seed_dir}
      ${copy}
      VERBATIM)
  endif()
  add_dependencies(${target} ${target}_seeds)
  set(dirs ${seed_dir})
  set(regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
  if(EXISTS ${regressions})
    list(APPEND dirs ${regressions})
  endif()
  add_test(NAME fuzz.${target}.seeds COMMAND ${target} -runs=0 -timeout=30 ${dirs})
  # libFuzzer skips exit handlers: scratch files go to the build tree.
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz_tmp)
  set_tests_properties(fuzz.${target}.seeds PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT TMPDIR=${CMAKE_BINARY_DIR}/fuzz_tmp)
endfunction()

file(GLOB_RECURSE case_seeds CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/cases/*.toml ${PROJECT_SOURCE_DIR}/common/tests/invalid_cases/*.toml)
dembench_add_fuzzer(fuzz_case SOURCES fuzz_case.cpp LIBS dembench::common SEEDS ${case_seeds})

file(GLOB campaign_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/campaigns/*.toml)
dembench_add_fuzzer(fuzz_campaign SOURCES fuzz_campaign.cpp LIBS dembench::common SEEDS ${campaign_seeds})

# The trajectory seeds are written by the real writer, so they follow the
# schema as it is today; make_trajectory_seeds is an ordinary program.
add_executable(make_trajectory_seeds make_trajectory_seeds.cpp)
dembench_set_warnings(make_trajectory_seeds)
target_link_libraries(make_trajectory_seeds PRIVATE dembench::common)
target_compile_definitions(make_trajectory_seeds PRIVATE DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}")
add_custom_target(fuzz_trajectory_bytes_seeds
  COMMAND make_trajectory_seeds ${CMAKE_BINARY_DIR}/fuzz_seeds/fuzz_trajectory_bytes VERBATIM)
dembench_add_fuzzer(fuzz_trajectory_bytes SOURCES fuzz_trajectory_bytes.cpp LIBS dembench::common)
