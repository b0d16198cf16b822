#!/bin/sh
# The cost-growth records of cfddem-bench coupled, ROUNDS rounds, each round every record once:
#   grid       the reference bed's particles at t = 1 s (bubbling) on grids of 1/4, 1/2, 1, 2 and 4
#              times the reference grid's 7,280 cells over the same domain (x and z refined together,
#              two cells deep), the gas from the scene's initial field (--particles-from, 50 untimed
#              steps), exact method, 1 and 2 threads
#   particles  the settled bed scaled to 1/4, 1 and 4 times the particles, the width and its cells
#              with it (--scales), exact and PCM, 1 and 2 threads
# Usage: run_scaling.sh CFDDEM_BENCH STATE ROUNDS OUT_DIR
set -eu
bench=$1 state=$2 rounds=$3 out=$4
mkdir -p "$out"
grids="13,2,70 18,2,99 26,2,140 37,2,198 52,2,280"
for r in $(seq 1 "$rounds"); do
  for g in $grids; do
    "$bench" coupled --particles-from "$state" --cells "$g" --untimed-steps 50 --scales 1 --methods exact \
      --threads 2,1 --steps 100 --json > "$out/grid_$(echo "$g" | tr , x)_r$r.json"
  done
  "$bench" coupled --scales 0.25,1,4 --methods exact,pcm --threads 2,1 --steps 20 --json > "$out/particles_r$r.json"
done
