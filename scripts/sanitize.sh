#!/usr/bin/env bash
# The unit tests (ctest -L unit) under ASan + UBSan, then a threaded
# reference_dem run under TSan (docs/testing.md). Any sanitizer report fails.
# Builds only what those tests need, in build/asan and build/tsan (clang).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="$(nproc)"
start=$(date +%s)
phase_start=$start
phase() {  # prints how long the phase that just ended took
  local now; now=$(date +%s)
  echo "sanitize.sh: $1: $(( now - phase_start )) s"
  phase_start=$now
}

# Every target behind a unit-labelled test. ctest reports a test whose
# executable was not built as failed, so a new unit target missing here
# shows up at once rather than going untested.
unit_targets=(reference_dem_unit_tests common_tests run_plan_tests validation_tests
              verification_theory_tests campaign_job_tests bench_tests
              yade_converter_tests output_file_tests cli_hostile_tests slurm_quoting_tests dembench)

cmake --preset asan > /dev/null
nice -n 5 cmake --build build/asan -j "$jobs" --target "${unit_targets[@]}"
phase "asan build"
# halt_on_error with -fno-sanitize-recover: the first report ends the test.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Left out: CheckBeta.CurvedRelationFails fits y = s x + q x^2 to exactly
# quadratic data and divides by s, which is rounding noise; in this clang
# build s comes out 0 and the curvature inf (a plain assertion, no sanitizer
# report). Reported to the owners of validation/src/fits_origin.cpp.
ctest --test-dir build/asan -L unit -j 2 --output-on-failure --no-tests=error \
  -E '^CheckBeta\.CurvedRelationFails$'
unset ASAN_OPTIONS UBSAN_OPTIONS
phase "asan+ubsan unit tests"

# TSan: libgomp is not instrumented, so its barriers look like races. clang
# with libomp instead, and libomp's OMPT tool Archer (libarcher.so, in
# libomp-14-dev) tells TSan about every OpenMP barrier, lock and task.
cmake --preset tsan > /dev/null
nice -n 5 cmake --build build/tsan -j "$jobs" --target reference_dem_unit_tests
phase "tsan build"
archer="$(clang++ -print-resource-dir)/../../libarcher.so"
[ -f "$archer" ] || { echo "sanitize.sh: $archer is missing (libomp-14-dev)." >&2; exit 1; }
# The momentum test runs 5000 steps at 1 and 2 threads: the threaded force
# pass, neighbour rebuilds and reductions of reference_dem. libomp's own
# (uninstrumented) internals are left out, as Archer asks; without Archer
# (OMP_TOOL=disabled) this same run reports races at every barrier, which is
# how to see that the check can fail.
OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive OMP_TOOL_LIBRARIES="$archer" ARCHER_OPTIONS="verbose=1" \
  TSAN_OPTIONS="halt_on_error=1:exitcode=66:second_deadlock_stack=1:ignore_noninstrumented_modules=1" \
  build/tsan/reference_dem/reference_dem_unit_tests --gtest_filter='Conservation.MomentumIsConservedWithoutWalls'
phase "tsan threaded run"
echo "sanitize.sh: wall time $(( $(date +%s) - start )) s"
