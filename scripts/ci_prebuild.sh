#!/usr/bin/env bash
# CI's later builds ahead of their steps (.ci/run): `make build-<check>` for each check named on the
# command line (sanitize, fuzz, threads), one after the other, each under SCHED_IDLE, so that they
# take only processor time the running step leaves idle (its serial tests, its configure, its last
# links, the fuzzers' odd round) and slow no step. Each build runs in a session of its own, its id in
# build/ci-prebuild/<check>.pid, so that .ci/run can put that one build back to normal priority when
# its step comes and wait for it. When a build ends: build/ci-prebuild/<check>.done, or <check>.failed
# (its step then runs the same build in the foreground and shows the error). Log: <check>.log.
#
#   scripts/ci_prebuild.sh sanitize fuzz threads
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1

dir=build/ci-prebuild
mkdir -p "$dir"
child=""
trap '[ -n "$child" ] && kill -TERM -- "-$child" 2> /dev/null; exit 143' TERM INT HUP
for check in "$@"; do
  rm -f "$dir/$check.done" "$dir/$check.failed"
  start=$(date +%s)
  setsid chrt --idle 0 make "build-$check" > "$dir/$check.log" 2>&1 &
  child=$!
  echo "$child" > "$dir/$check.pid"
  if wait "$child"; then result="done"; else result="failed"; fi
  child=""
  echo "ci_prebuild: make build-$check $result after $(( $(date +%s) - start )) s" >> "$dir/$check.log"
  touch "$dir/$check.$result"
done
