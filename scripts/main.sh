#!/usr/bin/env bash
# The README's main command: set up, build, then run the suite's main job:
# list the engines, validate every case and campaign in cases/, and run the
# quick campaign on every installed engine, ending with the report.
#   OUT=DIR (default build/quick-campaign), JOBS=N (default: cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" release
dembench="$root/build/release/app/dembench"
out="${OUT:-$root/build/quick-campaign}"
cd "$root"
"$dembench" engines
mapfile -t files < <(find cases -name '*.toml' | sort)
"$dembench" check-case --quiet "${files[@]}"
engines=$("$dembench" engines | awk 'NR > 1 && $2 == "yes" && $3 == "yes" {print $1}' | paste -sd, -)
echo "main: running the quick campaign on: $engines"
status=0
"$dembench" campaign cases/campaigns/quick.toml --engines "$engines" -j "${JOBS:-$(nproc)}" -o "$out" || status=$?
echo "main: report at $out/report.html (summary: $out/summary.md)"
# 3: some paper claims were not reproduced; a finding shown in the report.
[ "$status" -eq 0 ] || [ "$status" -eq 3 ] || exit "$status"
