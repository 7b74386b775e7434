#!/bin/sh
# Runs each libFuzzer target of a LUXBOUND_FUZZ tree for SECONDS and prints, per target, the
# executions run and the crashes found (fuzz/README.md). Usage:
#   fuzz/run.sh BUILD_DIR SECONDS TARGET...
# Each target grows its own corpus in WORK/fuzz-corpus/TARGET, started from the seeds in
# fuzz/corpus/TARGET (so runs add up); a crash, leak, timeout or sanitizer report stops that
# target and leaves its input in WORK/fuzz-crashes/TARGET/. WORK is $FUZZ_WORK, else BUILD_DIR. Exit status 1 if any target
# found one. Targets run one after the other (a fuzzer keeps a core busy). FUZZ_TIMEOUT
# (default 30 s) is how long one input may run before it counts as a hang: raise it for runs
# at nice 19 on a busy machine, where a starved process can exceed it on a 0.5 s input.
set -u
build=$1
seconds=$2
shift 2
src=$(cd "$(dirname "$0")" && pwd)
status=0
work=${FUZZ_WORK:-$build}

run_one() {
  target=$1
  corpus=$work/fuzz-corpus/$target
  crashes=$work/fuzz-crashes/$target
  log=$work/fuzz-logs/$target.log
  mkdir -p "$corpus" "$crashes" "$work/fuzz-logs"
  dict=
  [ -f "$src/dict/$target.dict" ] && dict=-dict=$src/dict/$target.dict
  "$build/bin/$target" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-30}" -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$crashes/" $dict "$corpus" "$src/corpus/$target" \
    > "$log" 2>&1
  code=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  # slow-unit-* files only say an input took over 10 s (on a starved machine, often no bug).
  found=$(find "$crashes" -type f ! -name 'slow-unit-*' | wc -l)
  printf '%-24s %6s s %12s executions %3s crashes (exit %s; log %s)\n' "$target" "$seconds" \
    "${runs:-?}" "$found" "$code" "$log"
  [ "$code" -eq 0 ] && [ "$found" -eq 0 ]
}

for target in "$@"; do
  run_one "$target" || status=1
done
exit $status
