#!/bin/sh
# Time to a guaranteed relative width on the work plane of the office with diffuse ceiling
# panels (scenes/lambertian-office.json: the demo office before its photometric luminaires,
# kept so that this table stays comparable), per guaranteed criterion and, for the exhaustive
# criterion, per scheme of interreflection bounds (constant, residual):
# `luxbound solve scenes/lambertian-office.json --target-relative R` on every core, until all
# 84 points meet R or the
# time cap ends the solve. Writes OUT_DIR/time_to_target.md. `make bench` runs it.
# Usage: bench/time_to_target.sh LUXBOUND_BINARY OUT_DIR [TARGET [MAX_SECONDS]]
set -eu
luxbound=$1
out_dir=$2
target=${3:-0.1}
max_seconds=${4:-120}
threads=$(nproc)
scene="$(dirname "$0")/../scenes/lambertian-office.json"
table="$out_dir/time_to_target.md"
mkdir -p "$out_dir"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

{
  echo "# Time to a guaranteed relative width on the work plane of scenes/lambertian-office.json"
  echo
  echo "Written by \`bench/time_to_target.sh\` (\`make bench\` runs it). Do not edit: re-run."
  echo
  echo "- date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "- machine: $threads hardware threads (nproc), $(uname -m)"
  echo "- source: git $(git -C "$(dirname "$0")/.." rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "- every run: \`luxbound solve scenes/lambertian-office.json --target-relative $target --criterion C --scheme S --threads $threads --max-seconds $max_seconds\`; *time* is the solve's own (the summary's), *met* whether all 84 points met the target, *largest* the largest width / upper over the points at the end"
  echo
  echo "| criterion | scheme | met | time (s) | elements | links | peak memory (MiB) | largest width / upper | stop |"
  echo "|---|---|---|---:|---:|---:|---:|---:|---|"
} > "$table"

for run in exhaustive:constant exhaustive:residual linear:constant simple:constant \
  certified:constant; do
  criterion=${run%:*}
  scheme=${run#*:}
  echo "time_to_target: $criterion, $scheme scheme, target $target, up to $max_seconds s" >&2
  "$luxbound" solve "$scene" --target-relative "$target" --criterion "$criterion" \
    --scheme "$scheme" --threads "$threads" --max-seconds "$max_seconds" > "$tmp/out.txt" 2> /dev/null
  # "solved with criterion C in T s: E elements, L links, R refinement rounds, ..., peak memory M MiB"
  solved=$(grep '^solved with criterion' "$tmp/out.txt")
  time_s=$(echo "$solved" | sed -n 's/.* in \([0-9.]*\) s: .*/\1/p')
  elements=$(echo "$solved" | sed -n 's/.*: \([0-9]*\) elements.*/\1/p')
  links=$(echo "$solved" | sed -n 's/.* \([0-9]*\) links.*/\1/p')
  memory=$(echo "$solved" | sed -n 's/.*peak memory \([0-9]*\) MiB.*/\1/p')
  largest=$(sed -n 's/^worst point: .*, \([0-9.]*%\) of its upper bound)$/\1/p' "$tmp/out.txt")
  if grep -q '^targets (.*): all met' "$tmp/out.txt"; then
    met=yes
    stop="targets met"
  else
    met=no
    stop=$(sed -n 's/^targets (.*): NOT all met: \([^;]*\).*/\1/p' "$tmp/out.txt")
  fi
  echo "| $criterion | $scheme | $met | $time_s | $elements | $links | $memory | $largest | $stop |" >> "$table"
done
echo "wrote $table" >&2
