#!/bin/sh
# Side-by-side throughput of LIGGGHTS 3.8 and cfddem on the settled reference bed, same machine.
# The machine is shared and its speed drifts by 15-30 % from one minute to the next, so the codes
# alternate: each of ROUNDS rounds runs LIGGGHTS once per process count (10,000 steps each), then
# cfddem-bench once per thread count, and make_report.py takes each round's ratio (runs about a
# minute apart) and the median over rounds. A full `cfddem-bench dem --json` (all scales) follows
# for the scaling table.
# Needs: apt-get install liggghts; /tmp/liggghts-bench holding a copy of liggghts/ (this folder) with
# settled.restart (liggghts -in in.settle -log logs/log.settle -screen logs/screen.settle, about
# 6 minutes; `-screen none` crashes in its insertion region); CFDDEM_BENCH built from this commit.
# Run with nothing else busy; then copy $out/* here and run python3 make_report.py.
set -eu
out=${OUT:-/tmp/dem_compare}
rounds=${ROUNDS:-5}
bench=${CFDDEM_BENCH:-/tmp/dem-bench-build/cfddem-bench}
here=$(cd "$(dirname "$0")" && pwd)
bed=$here/../../../solver/scenes/reference_bed_settled.csv
mkdir -p "$out"
rm -f "$out"/liggghts_round*.tsv "$out"/cfddem_round*.json
echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg) nproc $(nproc) commit $(git -C "$here" rev-parse --short HEAD)" > "$out/machine.txt"
lscpu | grep -E "Model name|Thread|Core|Socket" >> "$out/machine.txt"
: > "$out/liggghts_bench.out"
for r in $(seq "$rounds"); do
  (cd /tmp/liggghts-bench && rm -f "round$r.tsv" && \
    REPS=1 NSTEPS=10000 MODELS=history NPS="1 2" CASES=settled AUTOGRID=0 QUIET_BUSY=0.3 QUIET_WAIT=30 \
    TSV="round$r.tsv" python3 bench.py >> "$out/liggghts_bench.out" 2>&1 && cp "round$r.tsv" "$out/liggghts_round$r.tsv")
  "$bench" dem --bed "$bed" --scales 1 --repeats 1 --json > "$out/cfddem_round$r.json"
  echo "round $r done $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"
done
"$bench" dem --bed "$bed" --json > "$out/cfddem_dem_bench.json"
echo "cfddem scales done $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"
