#!/usr/bin/env bash
# Runs every libFuzzer target for a fixed time on its seed corpus
# (docs/testing.md). Any crash, sanitizer report, escaped non-dembench
# exception, timeout or out-of-memory fails the script; the input is saved
# under build/fuzz/artifacts/<target>/. Options by environment:
#   DEMBENCH_FUZZ_SECONDS  time per target (default 60, CI's budget)
#   DEMBENCH_FUZZ_JOBS     targets run at once (default 2)
#   DEMBENCH_FUZZ_TARGETS  space-separated subset of the targets
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
start=$(date +%s)
seconds="${DEMBENCH_FUZZ_SECONDS:-60}"
parallel="${DEMBENCH_FUZZ_JOBS:-2}"

# target, its directory, -max_len (bytes): a little over the largest seed so
# mutations can grow an input without the run drifting into huge ones.
declare -A dir=([fuzz_case]=common/fuzz [fuzz_campaign]=common/fuzz
                [fuzz_trajectory_bytes]=common/fuzz [fuzz_criteria]=validation/fuzz
                [fuzz_extract_trajectory]=validation/fuzz)
declare -A max_len=([fuzz_case]=8192 [fuzz_campaign]=8192 [fuzz_trajectory_bytes]=262144
                    [fuzz_criteria]=16384 [fuzz_extract_trajectory]=256)
# The structure-aware target runs a few inputs a second: libFuzzer's slow
# growth of the length limit would keep it at 4-byte inputs (no edits) for
# the whole run, so it starts at its full length.
declare -A extra=([fuzz_extract_trajectory]=-len_control=0)
# fuzz_trajectory_bytes is left out by default: mutated HDF5 metadata reaches
# bugs in libhdf5 1.10 itself (a heap overflow under H5Aexists within a
# minute, common/fuzz/hdf5_findings/), which no check of ours can prevent and
# which would fail CI at random. Run it by naming it in DEMBENCH_FUZZ_TARGETS.
read -r -a targets <<< "${DEMBENCH_FUZZ_TARGETS:-fuzz_case fuzz_campaign fuzz_criteria fuzz_extract_trajectory}"

cmake --preset asan > /dev/null
nice -n 5 cmake --build build/asan -j "$(nproc)" --target "${targets[@]}"
echo "fuzz.sh: build: $(( $(date +%s) - start )) s"

# Scratch files of the targets stay in memory where possible. libFuzzer
# ends without running exit handlers, so the whole scratch tree goes here.
scratch_parent=/tmp
if [ -d /dev/shm ] && [ -w /dev/shm ]; then scratch_parent=/dev/shm; fi
TMPDIR="$(mktemp -d "$scratch_parent/dembench-fuzz.XXXXXX")"
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# One target: the working corpus (build/fuzz/corpus/<t>, kept between runs)
# gets the new inputs; seeds and saved regressions are read only.
run_one() {
  local t="$1" out="build/fuzz"
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
  local corpora=("$out/corpus/$t" "build/asan/fuzz_seeds/$t")
  [ -d "${dir[$t]}/regressions/$t" ] && corpora+=("${dir[$t]}/regressions/$t")
  "build/asan/${dir[$t]}/$t" -max_total_time="$seconds" -max_len="${max_len[$t]}" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/$t/" ${extra[$t]:-} "${corpora[@]}" > "$out/$t.log" 2>&1
}

mkdir -p build/fuzz
failed=()
pids=()
names=()
wait_one() {  # waits for the oldest running target and records its result
  local rc=0
  wait "${pids[0]}" || rc=$?
  local t="${names[0]}" log="build/fuzz/${names[0]}.log"
  pids=("${pids[@]:1}"); names=("${names[@]:1}")
  local done_line execs
  done_line="$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)"
  execs="$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}' || true)"
  echo "fuzz.sh: $t: rc $rc, ${execs:-?} executions; ${done_line:-no DONE line}"
  if [ "$rc" -ne 0 ]; then
    failed+=("$t")
    echo "fuzz.sh: $t failed; from $log:" >&2
    grep -m1 -A24 -E 'ERROR:|dembench fuzz finding|deadly signal|runtime error' "$log" >&2 || tail -30 "$log" >&2
    grep -E 'Test unit written to' "$log" >&2 || true
  fi
}
for t in "${targets[@]}"; do
  [ -n "${dir[$t]:-}" ] || { echo "fuzz.sh: unknown target '$t'." >&2; exit 2; }
  run_one "$t" & pids+=($!); names+=("$t")
  if [ "${#pids[@]}" -ge "$parallel" ]; then wait_one; fi
done
while [ "${#pids[@]}" -gt 0 ]; do wait_one; done

echo "fuzz.sh: wall time $(( $(date +%s) - start )) s"
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]} (inputs under build/fuzz/artifacts/)." >&2
  exit 1
fi
