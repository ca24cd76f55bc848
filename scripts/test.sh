#!/usr/bin/env bash
# The README's test command: set up, build (warnings as errors), run every
# test (labels unit, engine, physics). Pass ctest options after it, e.g.
#   scripts/test.sh -L unit
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
start=$(date +%s)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" ci
cd "$root"
ctest --preset ci -j 2 "$@"
echo "test.sh: wall time $(( $(date +%s) - start )) s"
