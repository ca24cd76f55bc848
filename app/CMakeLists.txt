add_executable(dembench
  main.cpp
  cmd_engines.cpp
  cmd_check_case.cpp
  cmd_prepare.cpp
  cmd_run.cpp
  cmd_extract.cpp
  cmd_report.cpp
  cmd_verify.cpp
  cmd_bench.cpp
  cmd_campaign.cpp
)
target_link_libraries(dembench PRIVATE dembench::adapters dembench::validation
  dembench::common CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(dembench PRIVATE DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}")
dembench_set_warnings(dembench)

if(DEMBENCH_BUILD_TESTS)
  # The command line itself, as a user runs it.
  file(GLOB_RECURSE shipped_cases CONFIGURE_DEPENDS "${DEMBENCH_SOURCE_DIR}/cases/*.toml")
  add_test(NAME cli.check_case_shipped COMMAND dembench check-case --quiet ${shipped_cases})
  set_tests_properties(cli.check_case_shipped PROPERTIES LABELS unit)
  add_test(NAME cli.check_case_reports_every_error
    COMMAND dembench check-case "${DEMBENCH_SOURCE_DIR}/common/tests/invalid_cases/unknown_key.toml")
  set_tests_properties(cli.check_case_reports_every_error PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "unknown_key.toml:[0-9]+: key 'driving.top_velocty': is not a known key here; did you mean 'top_velocity'")
  add_test(NAME cli.check_case_fails_on_bad_input
    COMMAND dembench check-case "${DEMBENCH_SOURCE_DIR}/common/tests/invalid_cases/missing_key.toml")
  set_tests_properties(cli.check_case_fails_on_bad_input PROPERTIES LABELS unit WILL_FAIL TRUE)
  add_test(NAME cli.engines_finds_external_engines COMMAND dembench engines)
  set_tests_properties(cli.engines_finds_external_engines PROPERTIES LABELS engine
    PASS_REGULAR_EXPRESSION "liggghts +yes +[a-z]+ +3\\.8\\.0.*yade +yes +[a-z]+ +2023\\.02a")
endif()
