#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`: clang, ASan + UBSan) and runs
# each for a bounded time from the committed seed corpus (fuzz/corpus/<target>/)
# plus the crash regressions (fuzz/regressions/<target>/). Prints executions,
# executions/s and corpus size per target; fails if any target finds a crash, a
# sanitizer report, a timeout (> 5 s for one input) or an out-of-memory.
#
#   FUZZ_SECONDS=60 scripts/fuzz.sh            # default 60 s per target
#   FUZZ_BUILD_DIR=build/h-fuzz scripts/fuzz.sh
#   FUZZ_TARGETS="fuzz_config" scripts/fuzz.sh
#   FUZZ_PARALLEL=1 scripts/fuzz.sh             # one target at a time (default 2 at once)
#   FUZZ_MERGE=1 scripts/fuzz.sh                # afterwards, merge the new coverage
#                                               # into the committed fuzz/corpus/
#   FUZZ_BUILD_ONLY=1 scripts/fuzz.sh           # build the targets, fuzz nothing (make build-fuzz)
# A crash leaves its input in <build>/artifacts/<target>/: copy it to
# fuzz/regressions/<target>/ (the GoogleTest fuzz_regression_test replays it).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FUZZ_SECONDS:-60}"
build_dir="${FUZZ_BUILD_DIR:-build/fuzz}"
targets="${FUZZ_TARGETS:-fuzz_config fuzz_voltage_csv fuzz_sweep_spec fuzz_run_log fuzz_datagram}"
flags=(-max_len=4096 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1)

mkdir -p "$(dirname "$build_dir")"
echo "fuzz: building the targets in $build_dir" >&2
cmake --preset fuzz -B "$build_dir" > "$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log" >&2; exit 1; }
# shellcheck disable=SC2086
cmake --build "$build_dir" --target $targets -j "${FUZZ_JOBS:-2}"
if [ "${FUZZ_BUILD_ONLY:-0}" = "1" ]; then exit 0; fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# One target: fuzz it, then write its summary line to $build_dir/<target>.summary and
# exit non-zero on a finding. FUZZ_PARALLEL targets run at once (default 2, one per core:
# libFuzzer is single-threaded, so each still gets its FUZZ_SECONDS of a whole core).
fuzz_one() {
  local target="$1" name bin seeds regressions work artifacts log seed_count start end rc
  name="${target#fuzz_}"
  bin="$build_dir/bin/$target"
  seeds="fuzz/corpus/$name"
  regressions="fuzz/regressions/$name"
  work="$build_dir/corpus/$name"
  artifacts="$build_dir/artifacts/$name/"
  log="$build_dir/$target.log"
  rm -rf "$work" "$artifacts"
  mkdir -p "$work" "$artifacts"
  cp "$seeds"/* "$work"/ 2>/dev/null || true
  if [ -d "$regressions" ]; then cp "$regressions"/* "$work"/ 2>/dev/null || true; fi
  seed_count=$(find "$work" -type f | wc -l)

  echo "fuzz: $target for ${seconds}s from $seed_count seed inputs" >&2
  start=$(date +%s.%N)
  rc=0
  "$bin" "${flags[@]}" -max_total_time="$seconds" -artifact_prefix="$artifacts" "$work" > "$log" 2>&1 || rc=$?
  end=$(date +%s.%N)

  local execs rate new_units rss last cov corp files wall
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  new_units=$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  # libFuzzer's last status line: "#N DONE cov: C ft: F corp: K/SIZE ...".
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9A-Za-z]*\).*/\1/p' <<< "$last")
  files=$(find "$work" -type f | wc -l)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  echo "$target: ${execs:-?} executions in ${wall} s (${rate:-?} exec/s), coverage ${cov:-?} edges, corpus ${corp:-?} (inputs/bytes) after the run, $files files on disk (from $seed_count seeds; ${new_units:-?} new inputs added), peak RSS ${rss:-?} MB" > "$build_dir/$target.summary"
  if [ "$rc" -ne 0 ]; then
    {
      echo "fuzz: $target FAILED (exit $rc); last lines of $log:"
      tail -n 60 "$log"
      echo "fuzz: crash inputs in $artifacts:"
      ls -la "$artifacts"
      echo "fuzz: copy them to fuzz/regressions/$name/ and fix the bug"
    } >&2
    return 1
  fi
  if [ "${FUZZ_MERGE:-0}" = "1" ]; then
    "$bin" "${flags[@]}" -merge=1 "$seeds" "$work" >> "$log" 2>&1
    echo "fuzz: merged new coverage into $seeds ($(find "$seeds" -type f | wc -l) files)" >&2
  fi
}

status=0
parallel="${FUZZ_PARALLEL:-2}"
pids=()
for target in $targets; do
  rm -f "$build_dir/$target.summary"
  fuzz_one "$target" &
  pids+=("$!")
  if [ "${#pids[@]}" -ge "$parallel" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
summary=()
for target in $targets; do
  summary+=("$(cat "$build_dir/$target.summary" 2>/dev/null || echo "$target: no summary (it did not finish)")")
done

echo "fuzz: summary"
for line in "${summary[@]}"; do echo "  $line"; done
if [ "$status" -ne 0 ]; then echo "fuzz: FAILED" >&2; fi
exit "$status"
