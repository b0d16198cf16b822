#!/bin/sh
# Side by side in each round: the bubbling bench's reference-grid record (26x2x140, exact, from the
# whole t = 1 s state, 2 and 1 threads) and its lower-limit record (41x4x225 from the same
# particles) at intermediate p' tolerances 1e-10 (the default: every solve to the final tolerance),
# 1e-2 and 1e-1. Usage: run_bench.sh CFDDEM_BENCH STATE ROUNDS OUT_DIR
set -eu
bench=$1 state=$2 rounds=$3 out=$4
tolerances=1e-10,1e-2,1e-1
mkdir -p "$out"
for r in $(seq 1 "$rounds"); do
  "$bench" coupled --from-state "$state" --scales 1 --methods exact --threads 2,1 --steps 200 \
    --intermediate-pressure-tolerances $tolerances --json > "$out/reference_r$r.json"
  "$bench" coupled --particles-from "$state" --cells 41,4,225 --untimed-steps 50 --scales 1 --methods exact \
    --threads 2 --steps 100 --intermediate-pressure-tolerances $tolerances --json > "$out/lower_r$r.json"
done
