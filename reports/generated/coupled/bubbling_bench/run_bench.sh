#!/bin/sh
# The bubbling records of cfddem-bench coupled, ROUNDS rounds, each round every record once:
#   reference  the reference grid (26x2x140, S_c/d_p 2.38) from the whole state, exact and PCM 0.35,
#              2 and 1 threads
#   transfer   the same grid from the state's particles only, the gas from the scene's initial field
#              (--particles-from, 50 untimed steps): checks that the lower-limit records' start
#              gives the reference grid's figures
#   lower      the lower-limit grid of campaign 4 (41x4x225, S_c/d_p 1.38) from the same particles
# Usage: run_bench.sh CFDDEM_BENCH STATE ROUNDS OUT_DIR
set -eu
bench=$1 state=$2 rounds=$3 out=$4
mkdir -p "$out"
for r in $(seq 1 "$rounds"); do
  "$bench" coupled --from-state "$state" --scales 1 --methods exact,pcm --threads 2,1 --steps 200 --json \
    > "$out/reference_r$r.json"
  "$bench" coupled --particles-from "$state" --untimed-steps 50 --scales 1 --methods exact --threads 2 \
    --steps 200 --json > "$out/transfer_r$r.json"
  "$bench" coupled --particles-from "$state" --cells 41,4,225 --untimed-steps 50 --scales 1 --methods exact \
    --threads 2 --steps 100 --json > "$out/lower_r$r.json"
done
