#!/usr/bin/env bash
# The README's main command: set up, build, then run the suite's main job.
# Today that is: list the engines, and validate every case and campaign in
# cases/ (printing the derived quantities of each).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" release
dembench="$root/build/release/app/dembench"
cd "$root"
"$dembench" engines
mapfile -t files < <(find cases -name '*.toml' | sort)
"$dembench" check-case "${files[@]}"
