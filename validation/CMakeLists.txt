# dembench::validation — the one observable extractor (design §7), the paper's
# checks (design §8) with criteria as data (criteria.toml), and the report.
add_library(dembench_validation
  src/stats.cpp
  src/geometry.cpp
  src/extract.cpp
  src/extract_frames.cpp
  src/extract_walls.cpp
  src/extract_health.cpp
  src/extract_segregation.cpp
  src/extract_stream.cpp
  src/early_stop.cpp
  src/early_stop_replay.cpp
  src/run_info.cpp
  src/observables_json.cpp
  src/fits.cpp
  src/fits_segments.cpp
  src/fits_origin.cpp
  src/criteria.cpp
  src/verdict.cpp
  src/checks.cpp
  src/check_collapse.cpp
  src/check_density.cpp
  src/check_transition.cpp
  src/check_mu.cpp
  src/check_beta.cpp
  src/agreement.cpp
  src/law_decomposition.cpp
  src/rigidity.cpp
  src/report.cpp
  src/report_series.cpp
  src/report_figures.cpp
  src/report_tables.cpp
  src/report_rigidity.cpp
  src/report_matrix.cpp
  src/report_agreement.cpp
  src/report_summary.cpp
  src/report_runs.cpp
  src/report_details.cpp
)
add_library(dembench::validation ALIAS dembench_validation)
target_include_directories(dembench_validation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dembench_validation
  PUBLIC dembench::common Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE PkgConfig::TOMLPP)
# Default locations of the criteria file and the plotting script.
target_compile_definitions(dembench_validation PRIVATE
  DEMBENCH_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
dembench_set_warnings(dembench_validation)

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(validation_tests unit
    SOURCES
      tests/synthetic.cpp
      tests/synthetic_campaign.cpp
      tests/test_stats.cpp
      tests/test_geometry.cpp
      tests/test_extract.cpp
      tests/test_extract_hostile.cpp
      tests/test_health.cpp
      tests/test_segregation.cpp
      tests/test_fits.cpp
      tests/test_verdict.cpp
      tests/test_checks.cpp
      tests/test_check_transition.cpp
      tests/test_check_density.cpp
      tests/test_check_beta.cpp
      tests/test_report.cpp
      tests/test_report_matrix.cpp
      tests/test_rigidity.cpp
      tests/test_law_decomposition.cpp
    LIBS dembench::validation
    TIMEOUT 120)
  # The streaming extractor against the whole-file path (issue #18).
  dembench_add_test(extract_stream_tests unit
    SOURCES
      tests/synthetic.cpp
      tests/test_extract_stream.cpp
    LIBS dembench::validation
    TIMEOUT 120)
endif()
