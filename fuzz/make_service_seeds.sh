#!/bin/sh
# Writes fuzz/corpus/service_request_fuzzer/ from the text protos in fuzz/service_seeds/:
# the method byte (0 SubmitJob, 1 RenderMap) followed by the request's binary encoding.
set -eu
cd "$(dirname "$0")/.."
out=fuzz/corpus/service_request_fuzzer
mkdir -p "$out"
for f in fuzz/service_seeds/*.textproto; do
  name=$(basename "$f" .textproto)
  case "$name" in
    submit_*) type=luxbound.v1.SubmitJobRequest; byte='\000' ;;
    map_*) type=luxbound.v1.RenderMapRequest; byte='\001' ;;
    *) echo "unknown seed kind: $f" >&2; exit 1 ;;
  esac
  { printf "$byte"; grep -v '^#' "$f" | protoc -I proto --encode="$type" luxbound/v1/service.proto; } \
    > "$out/$name.bin"
done
ls -l "$out"
