#!/usr/bin/env bash
# The time of `ehagp reproduce` and `ehagp compare` with their figures (docs/benchmarks.md,
# issue 25): ROUNDS rounds (default 3), each timing BEFORE_BIN with BEFORE_TOOLS (another
# version's program and its tools/, e.g. main's build and checkout; skipped when unset: since
# round four `compare` starts its script with --wait-fd, which older scripts do not take, so a
# version's program goes with its own tools/), this tree's program and tools/, and this
# tree's with --pdf, alternately; then the runs without figures. One line per command: wall,
# user + sys, load average.
#   BEFORE_BIN=/work/main/build/release/bin/ehagp BEFORE_TOOLS=/work/main/tools \
#     bash bench/figure_bench.sh [build/release/bin/ehagp]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/release/bin/ehagp}"
rounds="${ROUNDS:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
variants=(after after-pdf)
if [ -n "${BEFORE_TOOLS:-}" ] || [ -n "${BEFORE_BIN:-}" ]; then
  if [ -z "${BEFORE_TOOLS:-}" ] || [ -z "${BEFORE_BIN:-}" ]; then
    echo "figure_bench.sh: give BEFORE_BIN and BEFORE_TOOLS together (a version's program with its tools/)" >&2
    exit 2
  fi
  variants=(before "${variants[@]}")
fi
timed() {
  local label="$1"
  shift
  /usr/bin/time -f "$label: wall %e s, user+sys %U+%S s, load $(cut -d' ' -f1 /proc/loadavg)" "$@" \
    > /dev/null 2> "$work/err" || { cat "$work/err" >&2; exit 1; }
  tail -n 1 "$work/err"
}
for round in $(seq "$rounds"); do
  for v in "${variants[@]}"; do
    tools="$PWD/tools"
    program="$bin"
    pdf=()
    if [ "$v" = before ]; then tools="$BEFORE_TOOLS" program="$BEFORE_BIN"; fi
    if [ "$v" = after-pdf ]; then pdf=(--pdf); fi
    rm -rf "$work/r" "$work/c"
    timed "round $round $v reproduce" env EHAGP="$program" EHAGP_TOOLS_DIR="$tools" "$program" reproduce \
      --out "$work/r" "${pdf[@]}"
    timed "round $round $v compare" env EHAGP="$program" EHAGP_TOOLS_DIR="$tools" "$program" compare \
      --scenario cobem2019-tuned --out "$work/c" "${pdf[@]}"
  done
done
rm -rf "$work/r" "$work/c"
timed "no figures: reproduce" "$bin" reproduce --no-figures --out "$work/r"
timed "no figures: compare" "$bin" compare --scenario cobem2019-tuned --no-figures --out "$work/c"
