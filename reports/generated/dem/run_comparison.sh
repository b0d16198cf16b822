#!/bin/sh
# Back-to-back throughput of LIGGGHTS 3.8 and cfddem on the settled reference bed, same machine,
# inside the exclusive CPU lock (run as: flock -x /tmp/cfddem-cpu.lock sh /tmp/dem_compare/run.sh).
out=/tmp/dem_compare
echo "start $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg) nproc $(nproc)" > $out/machine.txt
lscpu | grep -E "Model name|Thread|Core|Socket|MHz" >> $out/machine.txt
cd /tmp/liggghts-bench && rm -f results_dem_compare.tsv && \
  REPS=3 NSTEPS=10000 MODELS=history NPS="1 2" CASES=settled AUTOGRID=0 QUIET_BUSY=0.3 QUIET_WAIT=30 \
  TSV=results_dem_compare.tsv python3 bench.py > $out/liggghts_bench.out 2>&1
cp results_dem_compare.tsv $out/liggghts_results.tsv
echo "liggghts done $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" >> $out/machine.txt
cd /work/main && /tmp/dem-bench-build/cfddem-bench dem --json > $out/cfddem_dem_bench.json 2> $out/cfddem_dem_bench.err
echo "cfddem done $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)" >> $out/machine.txt
