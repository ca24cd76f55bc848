#!/usr/bin/env bash
# The CI scaling gate (bench/README.md, "The CI scaling gate"): reference_dem
# and LIGGGHTS side by side in one run on the replicated quick state, at
# three sizes over two decades, checked against bench/baseline.json. Exit
# status 3 when the gate trips. About 2 minutes on one core.
#   scripts/scaling_gate.sh [BUILD_DIR]     (default build/ci)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/ci}"
out="$(mktemp -d "${TMPDIR:-/tmp}/scaling_gate.XXXXXX")"
trap 'rm -rf "$out"' EXIT
start=$(date +%s)
"$build/app/dembench" prepare "$root/cases/shear_quick.toml" -o "$out/state.h5" > "$out/prepare.log"
"$build/app/dembench" bench --engines reference,liggghts --sizes 1000,10000,100000 \
  --steps 400 --repeats 5 --state "$out/state.h5" -o "$out/bench.json" \
  --check "$root/bench/baseline.json"
echo "scaling_gate.sh: passed in $(( $(date +%s) - start )) s"
