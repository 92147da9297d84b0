#!/usr/bin/env bash
# The time of `ehagp reproduce` and `ehagp compare` with their figures (docs/benchmarks.md,
# issue 25): ROUNDS rounds (default 3), each timing the figure scripts of BEFORE_TOOLS (a
# folder of another version's tools/, e.g. `git archive main tools | tar -x -C /tmp/main`;
# skipped when unset), of this tree's tools/, and of this tree's with --pdf, alternately;
# then the runs without figures. One line per command: wall, user + sys, load average.
#   BEFORE_TOOLS=/tmp/main/tools bash bench/figure_bench.sh [build/release/bin/ehagp]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/release/bin/ehagp}"
rounds="${ROUNDS:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
variants=(after after-pdf)
if [ -n "${BEFORE_TOOLS:-}" ]; then variants=(before "${variants[@]}"); fi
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
    pdf=()
    if [ "$v" = before ]; then tools="$BEFORE_TOOLS"; fi
    if [ "$v" = after-pdf ]; then pdf=(--pdf); fi
    rm -rf "$work/r" "$work/c"
    timed "round $round $v reproduce" env EHAGP_TOOLS_DIR="$tools" "$bin" reproduce --out "$work/r" "${pdf[@]}"
    timed "round $round $v compare" env EHAGP_TOOLS_DIR="$tools" "$bin" compare --scenario cobem2019-tuned \
      --out "$work/c" "${pdf[@]}"
  done
done
rm -rf "$work/r" "$work/c"
timed "no figures: reproduce" "$bin" reproduce --no-figures --out "$work/r"
timed "no figures: compare" "$bin" compare --scenario cobem2019-tuned --no-figures --out "$work/c"
