#!/bin/sh
# cfddem-bench binaries side by side from one bubbling state's particles, alternated rounds: the
# reference grid (2 and 1 threads, 200 steps), 33x3x183 (1 thread) and 41x4x225 (2 threads, 100 steps).
# Usage: run_ab.sh STATE ROUNDS OUT_DIR BENCH...   (the JSON files are named RECORD_BINARY_rROUND.json)
set -eu
state=$1 rounds=$2 out=$3; shift 3
mkdir -p "$out"
for r in $(seq 1 "$rounds"); do
  for b in "$@"; do
    v=$(basename "$b")
    "$b" coupled --particles-from "$state" --cells 26,2,140 --untimed-steps 50 --scales 1 --methods exact --threads 2,1 --steps 200 --json > "$out/ref_${v}_r$r.json"
    "$b" coupled --particles-from "$state" --cells 33,3,183 --untimed-steps 50 --scales 1 --methods exact --threads 1 --steps 100 --json > "$out/mid_${v}_r$r.json"
    "$b" coupled --particles-from "$state" --cells 41,4,225 --untimed-steps 50 --scales 1 --methods exact --threads 2 --steps 100 --json > "$out/lower_${v}_r$r.json"
  done
done
