#!/usr/bin/env bash
# Runs every libFuzzer harness of the fuzz preset for SECONDS each, two at a time (this
# machine's two cores; FUZZ_JOBS=N for another count), and prints a line per harness:
# executions, executions per second, and the findings it saved. Usage: tests/fuzz/run-fuzzers.sh BUILD_DIR SECONDS [HARNESS...]
# Each harness starts from its corpus in the repository (never written) and grows its own in
# BUILD_DIR/fuzz-corpus/; crashes, hangs and huge allocations go to BUILD_DIR/fuzz-findings/.
# Exits non-zero when any harness found something: add the input to tests/fuzz/corpus/HARNESS
# as regress-*, fix the defect, and the replay test keeps it fixed (docs/fuzzing.md).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(cd "$1" && pwd)
seconds=$2
shift 2
harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then
  mapfile -t harnesses < <(ls "$here/corpus")
fi

run_one() {
  local h=$1 build=$2 seconds=$3 here=$4
  local corpus=$build/fuzz-corpus/$h findings=$build/fuzz-findings/$h log=$build/fuzz-logs/$h.log
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  # -timeout: an input that takes over 10 s is a hang; -malloc_limit_mb: no input of a few KB
  # may ask for 512 MB at once; -rss_limit_mb: nor grow the process past 2 GB.
  local malloc_limit=512 asan=${ASAN_OPTIONS:-} more=()
  if [[ $h == broad_hdf5 || $h == apdm_hdf5 ]]; then
    # libhdf5 sizes its buffers from the file's header and handles a failed malloc (a
    # petabyte asked for is an error, not a crash): let a malloc over 2 GB fail, as it does
    # without overcommit. With overcommit it succeeds and is never touched (51 MB peak in the
    # release CLI); under ASan its shadow would be, and a 3 GB malloc became 2 GB of RSS. libhdf5 itself reads past
    # its buffers on some broken headers (tests/fuzz/upstream/): in fork mode a crash is
    # saved and the run goes on, so that the harness still covers BroadTrial.
    malloc_limit=2048
    asan=allocator_may_return_null=1:max_allocation_size_mb=2048${asan:+:$asan}
    more=(-fork=1 -ignore_crashes=1 -ignore_ooms=0)
  fi
  ASAN_OPTIONS=$asan LSAN_OPTIONS=suppressions=$here/../lsan.supp "$build/tests/fuzz/fuzz_$h" "$corpus" "$here/corpus/$h" \
    -max_total_time="$seconds" -timeout=10 -malloc_limit_mb="$malloc_limit" -rss_limit_mb=2048 \
    -print_final_stats=1 "${more[@]}" \
    -artifact_prefix="$findings/" >"$log" 2>&1 || true
  local runs rate found
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  if [[ -z $runs ]]; then # fork mode prints no final stats: its last status line
    runs=$(sed -n 's/^#\([0-9]*\):.*/\1/p' "$log" | tail -1)
    rate=$(sed -n 's/^#[0-9]*:.* exec\/s:* \([0-9]*\).*/\1/p' "$log" | tail -1)
  fi
  found=$(find "$findings" -type f | wc -l)
  printf '%-20s %12s runs %8s/s  %s findings  (%s)\n' "$h" "${runs:-?}" "${rate:-?}" "$found" "$log"
}
export -f run_one
printf "%s\n" "${harnesses[@]}" | xargs -P "${FUZZ_JOBS:-2}" -I{} bash -c 'run_one "$@"' _ {} "$build" "$seconds" "$here"
found=$(find "$build/fuzz-findings" -type f 2>/dev/null | wc -l)
if [[ $found -gt 0 ]]; then
  echo "fuzz: $found findings in $build/fuzz-findings" >&2
  exit 1
fi
