#!/usr/bin/env bash
# The README's test command: set up, build (warnings as errors), run every
# test (labels unit, engine, physics), then the unit tests under ASan/UBSan,
# a threaded reference_dem run under TSan and every fuzzer for 60 s
# (docs/testing.md; DEMBENCH_SANITIZE=0 skips those), and the scaling gate
# (scripts/scaling_gate.sh; DEMBENCH_SCALING_GATE=0 skips it). Pass ctest options
# after it, e.g.
#   scripts/test.sh -L unit
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
start=$(date +%s)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" ci
cd "$root"
ctest --preset ci -j 2 "$@"
echo "test.sh: main suite done after $(( $(date +%s) - start )) s"
# The scaling gate times engines, so it runs alone, after the tests
# (bench/README.md); DEMBENCH_SCALING_GATE=0 skips it.
if [ "${DEMBENCH_SCALING_GATE:-1}" != 0 ]; then
  bash "$root/scripts/scaling_gate.sh" "$root/build/ci"
fi
if [ "${DEMBENCH_SANITIZE:-1}" != 0 ]; then
  bash "$root/scripts/sanitize.sh"
  bash "$root/scripts/fuzz.sh"
fi
echo "test.sh: wall time $(( $(date +%s) - start )) s"
