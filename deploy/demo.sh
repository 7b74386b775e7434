#!/bin/sh
# The demo of `make demo`, through the service: starts luxbound-server on 127.0.0.1 (a free
# port) with a temporary data directory, submits the built-in office and streams its
# progress, prints the per-surface table, the luminaires and the EN 12464-1 verdict, writes the
# result JSON to OUT_DIR/demo-result.json, draws three maps into OUT_DIR
# (demo-workplane-estimate.png, demo-workplane-width.png, demo-camera.png) and stops the server (SIGTERM, then waits for it),
# also when a step fails or the script is interrupted.
#
# Usage (from the repository root): sh deploy/demo.sh [BUILD_DIR]    (default: build)
# Environment: OUT_DIR (default: out), DEMO_MAX_SECONDS (the solve's budget, default: 30).
set -eu

build_dir=${1:-build}
out_dir=${OUT_DIR:-out}
max_seconds=${DEMO_MAX_SECONDS:-30}
luxbound=$build_dir/bin/luxbound
server=$build_dir/bin/luxbound-server
for binary in "$luxbound" "$server"; do
  if [ ! -x "$binary" ]; then
    echo "demo: $binary is missing; build first (make build)" >&2
    exit 1
  fi
done

work=$(mktemp -d "${TMPDIR:-/tmp}/luxbound-demo.XXXXXX")
server_pid=

stop_server() {
  if [ -n "$server_pid" ]; then
    kill -TERM "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
    server_pid=
  fi
}

fail() {
  echo "demo: $*" >&2
  if [ -s "$work/server.log" ]; then
    echo "demo: the server's last log lines:" >&2
    tail -n 20 "$work/server.log" >&2
  fi
  exit 1
}

# EXIT runs on every way out; INT and TERM exit through it.
trap 'stop_server; rm -rf "$work"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# No shutdown grace: a job still running when the demo is interrupted is not waited for.
"$server" --listen 127.0.0.1:0 --data-dir "$work/data" --workers 1 --shutdown-grace-seconds 0 \
  >"$work/server.out" 2>"$work/server.log" &
server_pid=$!

# The server prints "listening on HOST:PORT" once it serves; give it 30 s.
tries=0
while ! grep -q '^listening on ' "$work/server.out"; do
  kill -0 "$server_pid" 2>/dev/null || { server_pid=; fail "luxbound-server exited at start"; }
  tries=$((tries + 1))
  [ "$tries" -le 300 ] || fail "luxbound-server did not start listening within 30 s"
  sleep 0.1 2>/dev/null || sleep 1
done
LUXBOUND_SERVER=$(sed -n 's/^listening on //p' "$work/server.out" | head -n 1)
export LUXBOUND_SERVER
echo "demo: luxbound-server listening on $LUXBOUND_SERVER (data in $work/data)" >&2

# The job name is the first line; progress streams on stderr; the outcome line follows. It
# runs in the background so that a signal reaches the traps at once (the shell defers traps
# while a foreground command runs); stopping the server then ends the watch.
echo "demo: submitting the built-in office (budget $max_seconds s)" >&2
echo 1 >"$work/submit.rc"
{
  "$luxbound" submit --demo --max-seconds "$max_seconds" --wait && echo 0 >"$work/submit.rc" ||
    echo $? >"$work/submit.rc"
} | tee "$work/submit.out" &
wait $! || true
[ "$(cat "$work/submit.rc")" = 0 ] || fail "the demo job did not succeed"
job=$(head -n 1 "$work/submit.out")

echo >&2
"$luxbound" result "$job" --format table || fail "cannot fetch the result of $job"

mkdir -p "$out_dir"
"$luxbound" result "$job" --format json >"$work/demo-result.json" ||
  fail "cannot fetch the result JSON of $job"
mv "$work/demo-result.json" "$out_dir/demo-result.json"
echo "result written to $out_dir/demo-result.json"

# The maps: the work plane's estimate with isolux lines, its range width (where the answer
# is still uncertain), and a view of the room from a ceiling corner (the office is 6 x 4 x 3 m).
"$luxbound" map "$job" --grid workplane --quantity estimate --isolux auto \
  --out "$out_dir/demo-workplane-estimate.png" || fail "cannot draw the work-plane estimate"
"$luxbound" map "$job" --grid workplane --quantity width --min 0 \
  --out "$out_dir/demo-workplane-width.png" || fail "cannot draw the work-plane range width"
"$luxbound" map "$job" --camera 0.3,0.3,2.6:4.5,3.0,0.8:0,0,1 --fov 70 --size 1200x800 \
  --out "$out_dir/demo-camera.png" || fail "cannot draw the camera view"

stop_server
echo "demo: luxbound-server stopped" >&2
