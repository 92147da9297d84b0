#!/usr/bin/env bash
# Builds a CMake build preset with its progress in a few lines (make demo): CMake's
# percentage at every 10 %, the full output in <build dir>/build.log, and on a failure
# the compiler's errors and the log's last lines.
#   scripts/quiet_build.sh PRESET [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="$1"
shift
dir="build/$preset"
log="$dir/build.log"
mkdir -p "$dir"
targets=()
for t in "$@"; do targets+=(--target "$t"); done
start=$(date +%s)
rc=0
cmake --build --preset "$preset" "${targets[@]}" 2>&1 | tee "$log" |
  awk -v tag="build" '
    match($0, /^\[ *[0-9]+%\]/) {
      p = substr($0, RSTART + 1, RLENGTH - 3) + 0
      step = int(p / 10) * 10
      if (step > shown) { printf "%s: %d%%\n", tag, step; shown = step; fflush() }
    }' || rc=$?
# pipefail: rc is the build's status when it failed.
if [ "$rc" -ne 0 ]; then
  echo "build: FAILED; the errors (full output in $log):" >&2
  grep -E 'error|Error' "$log" | head -n 40 >&2 || true
  tail -n 20 "$log" >&2
  exit 1
fi
echo "build: done in $(( $(date +%s) - start )) s (full output in $log)"
