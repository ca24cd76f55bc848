# The commands are a library so their logic (campaign runner, bench) can be
# unit-tested; the executable is main() alone.
add_library(dembench_cli STATIC
  cli_checks.cpp
  cmd_engines.cpp
  cmd_check_case.cpp
  cmd_prepare.cpp
  cmd_run.cpp
  cmd_extract.cpp
  cmd_early_stop.cpp
  cmd_report.cpp
  cmd_verify.cpp
  cmd_bench.cpp
  cmd_campaign.cpp
  campaign_layout.cpp
  campaign_job.cpp
  campaign_runner.cpp
  job_log.cpp
  campaign_slurm.cpp
  bench_runner.cpp
  engine_list.cpp
  verify_runner.cpp
  wait_policy.cpp
)
target_include_directories(dembench_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dembench_cli PUBLIC dembench::adapters dembench::validation dembench::verification
  dembench::common CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_definitions(dembench_cli PRIVATE DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}")
dembench_set_warnings(dembench_cli)

add_executable(dembench main.cpp)
target_link_libraries(dembench PRIVATE dembench_cli)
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
  add_test(NAME cli.version COMMAND dembench --version)
  set_tests_properties(cli.version PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "^dembench ${PROJECT_VERSION}\n$")
  # RDEM_MAX_ISA=avx2 holds reference_dem's force pass to its AVX2 copy,
  # on an AVX-512 machine too (the cap's point), and never to the AVX-512
  # one; a build without AVX2 (the asan preset) has only its scalar copy.
  # Any other value is refused.
  add_test(NAME cli.engines_reports_the_capped_force_pass COMMAND dembench engines)
  set_tests_properties(cli.engines_reports_the_capped_force_pass PROPERTIES LABELS unit
    ENVIRONMENT "RDEM_MAX_ISA=avx2" PASS_REGULAR_EXPRESSION "reference +yes +yes [^\n]*force pass: (avx2|scalar) copy")
  add_test(NAME cli.engines_refuses_an_unknown_isa COMMAND dembench engines)
  set_tests_properties(cli.engines_refuses_an_unknown_isa PROPERTIES LABELS unit
    ENVIRONMENT "RDEM_MAX_ISA=avx3" PASS_REGULAR_EXPRESSION "RDEM_MAX_ISA is 'avx3'. it takes avx2")
  add_test(NAME cli.engines_finds_external_engines COMMAND dembench engines)
  set_tests_properties(cli.engines_finds_external_engines PROPERTIES LABELS engine
    PASS_REGULAR_EXPRESSION "liggghts +yes +[a-z]+ +3\\.8\\.0.*yade +yes +[a-z]+ +2023\\.02a")
endif()

if(DEMBENCH_BUILD_TESTS)
  dembench_add_test(campaign_runner_tests physics
    SOURCES tests/test_campaign_runner.cpp
    LIBS dembench::common nlohmann_json::nlohmann_json
    TIMEOUT 900)
  target_compile_definitions(campaign_runner_tests PRIVATE DEMBENCH_EXE="$<TARGET_FILE:dembench>")
  add_dependencies(campaign_runner_tests dembench)

  dembench_add_test(campaign_job_tests unit
    SOURCES tests/test_campaign_job.cpp
    LIBS dembench_cli)
  target_compile_definitions(campaign_job_tests PRIVATE DEMBENCH_SOURCE_DIR="${DEMBENCH_SOURCE_DIR}")
  # The Chung & Ooi suite (verification/criteria.toml) on every engine.
  dembench_add_test(verification_engine_tests engine
    SOURCES tests/test_verify_engines.cpp
    LIBS dembench_cli
    TIMEOUT 400)
  # The command line's refusals, each a reproduction of an issue #17 defect.
  dembench_add_test(cli_hostile_tests unit
    SOURCES tests/test_cli_hostile.cpp
    LIBS dembench_cli)
  target_compile_definitions(cli_hostile_tests PRIVATE DEMBENCH_EXE="$<TARGET_FILE:dembench>")
  add_dependencies(cli_hostile_tests dembench)
  dembench_add_test(bench_tests unit
    SOURCES tests/test_bench.cpp
    LIBS dembench_cli)
  # --emit slurm's quoting, checked by running the scripts with bash (issue #17).
  dembench_add_test(slurm_quoting_tests unit
    SOURCES tests/test_slurm_quoting.cpp
    LIBS dembench_cli)
  add_test(NAME cli.bench_tiny_every_engine
    COMMAND dembench bench --engines reference,liggghts,yade --sizes 1000 --steps 200 --repeats 1
            --threads 1,2 -o ${CMAKE_CURRENT_BINARY_DIR}/bench_tiny/bench.json)
  # A second thread count adds a row for each engine that can use it.
  set_tests_properties(cli.bench_tiny_every_engine PROPERTIES LABELS engine TIMEOUT 600 PROCESSORS 2
    PASS_REGULAR_EXPRESSION "reference .*liggghts .*yade .*reference@2t ")
endif()

if(DEMBENCH_BUILD_TESTS)
  # Issue #18: `dembench extract` streams (its peak memory against the
  # trajectory's length), and what the commands print.
  dembench_add_test(extract_memory_tests unit
    SOURCES tests/test_extract_memory.cpp ${DEMBENCH_SOURCE_DIR}/validation/tests/synthetic.cpp
    LIBS dembench::validation)
  target_include_directories(extract_memory_tests PRIVATE ${DEMBENCH_SOURCE_DIR}/validation/tests)
  target_compile_definitions(extract_memory_tests PRIVATE DEMBENCH_EXE="$<TARGET_FILE:dembench>")
  add_dependencies(extract_memory_tests dembench)
  dembench_add_test(cli_messages_tests unit
    SOURCES tests/test_cli_messages.cpp
    LIBS dembench_cli)
  target_compile_definitions(cli_messages_tests PRIVATE DEMBENCH_EXE="$<TARGET_FILE:dembench>")
  add_dependencies(cli_messages_tests dembench)
  dembench_add_test(cli_engine_output_tests engine
    SOURCES tests/test_cli_engine_output.cpp
    LIBS dembench_cli)
  target_compile_definitions(cli_engine_output_tests PRIVATE DEMBENCH_EXE="$<TARGET_FILE:dembench>")
  add_dependencies(cli_engine_output_tests dembench)
endif()
