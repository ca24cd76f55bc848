# The particle-level verification suite (design §9, Chung & Ooi 2011): theory,
# measurement, criteria (criteria.toml) and judging. The runner behind
# `dembench verify`, which drives the engines, is the app's (app/verify_runner).
add_library(dembench_verification
  src/impact_theory.cpp
  src/impact_measure.cpp
  src/suite_load.cpp
  src/suite_judge.cpp
  src/results_output.cpp
  src/plots.cpp)
add_library(dembench::verification ALIAS dembench_verification)
target_include_directories(dembench_verification PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dembench_verification
  PUBLIC dembench::common
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
dembench_set_warnings(dembench_verification)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(verification_theory_tests unit
    SOURCES tests/test_impact_theory.cpp
    LIBS dembench::verification)
endif()
