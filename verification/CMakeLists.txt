# The particle-level verification suite (design §9, Chung & Ooi 2011): theory,
# measurement, criteria (criteria.toml) and the runner behind `dembench verify`.
add_library(dembench_verification
  src/impact_theory.cpp
  src/impact_measure.cpp
  src/suite_load.cpp
  src/suite_run.cpp
  src/results_output.cpp
  src/plots.cpp)
add_library(dembench::verification ALIAS dembench_verification)
target_include_directories(dembench_verification PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dembench_verification
  PUBLIC dembench::adapters dembench::common
  # validation depends on common alone, so this adds no cycle; it owns the
  # one Python/matplotlib launcher (run_plot_script) the plots use.
  PRIVATE dembench::validation fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
dembench_set_warnings(dembench_verification)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(verification_theory_tests unit
    SOURCES tests/test_impact_theory.cpp
    LIBS dembench::verification)
  dembench_add_test(verification_engine_tests engine
    SOURCES tests/test_verification_engines.cpp
    LIBS dembench::verification
    TIMEOUT 400)
endif()
