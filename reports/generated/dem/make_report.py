#!/usr/bin/env python3
"""Writes throughput.md and throughput.png in this folder from one back-to-back run of both codes:
liggghts_results.tsv (../shared/bench/liggghts/bench.py) and cfddem_dem_bench.json (cfddem-bench dem --json),
plus machine.txt (load before and after). Usage: python3 make_report.py (in this folder)."""
import csv, json, os, statistics, subprocess

here = os.path.dirname(os.path.abspath(__file__))
lig = list(csv.DictReader(open(os.path.join(here, "liggghts_results.tsv")), delimiter="\t"))
dem = json.load(open(os.path.join(here, "cfddem_dem_bench.json")))
machine = open(os.path.join(here, "machine.txt")).read().strip()

lig_med = {}
for np_ in sorted({int(r["np"]) for r in lig}):
    rows = [r for r in lig if int(r["np"]) == np_ and r["model"] == "history"]
    lig_med[np_] = (statistics.median(float(r["psteps_per_s"]) for r in rows), [float(r["loop_s"]) for r in rows], rows)

def ours(particles_scale, threads, history):
    for r in dem:
        if r["scale"] == particles_scale and r["threads"] == threads and r["tangential_history"] == history:
            return r
    return None

lines = ["# DEM throughput: cfddem vs LIGGGHTS 3.8, same machine, back to back", "",
         "Settled reference bed (17,560 spheres, k_n 1e4 N/m, e 0.9, mu 0.3, dt 5e-6 s, skin 0.5 mm, six walls).",
         "Particle-steps per second, medians of 3 timed runs. LIGGGHTS: Debian 3.8.0, `in.bed` on `settled.restart`,",
         "10,000 steps, `processors * 1 1`, 1 and 2 MPI processes. cfddem: `cfddem-bench dem --json` on",
         "`solver/scenes/reference_bed_settled.csv`, 1 and 2 OpenMP threads.", "",
         "Machine and load (from machine.txt):", "", "```", machine, "```", "",
         "| code | parallel | tangential history | particles | particle-steps/s | ratio to LIGGGHTS same parallelism |",
         "|---|---|---|---|---|---|"]
for np_ in sorted(lig_med):
    med, loops, rows = lig_med[np_]
    lines.append(f"| LIGGGHTS | {np_} MPI | yes | {rows[0]['atoms']} | {med:.3e} (loops {', '.join(f'{l:.1f}' for l in loops)} s) | 1 |")
for np_ in sorted(lig_med):
    r = ours(1.0, np_, True)
    if r:
        lines.append(f"| cfddem | {np_} thread(s) | yes | {r['particles']} | {r['particle_steps_per_second']:.3e} | "
                     f"{r['particle_steps_per_second'] / lig_med[np_][0]:.2f} |")
lines += ["", "All cfddem records (same run):", "",
          "| particles | threads | tangential history | steps | particle-steps/s | list builds | contacts/particle |",
          "|---|---|---|---|---|---|---|"]
for r in dem:
    lines.append(f"| {r['particles']} | {r['threads']} | {'yes' if r['tangential_history'] else 'no'} | {r['steps']} | "
                 f"{r['particle_steps_per_second']:.3e} | {r['list_builds']} | {r['contacts_per_particle']:.2f} |")
lines += ["", "Without history cfddem uses the viscous Coulomb tangential force (LIGGGHTS `tangential no_history`) on",
          "the bed settled with history: that bed slips and re-compacts, so it is a moving, not a static, case.",
          "1/4 and 4x beds: the settled bed cut to 22.5 mm width, or four copies side by side (360 mm), same height.", "",
          "Builds: cfddem is compiled for the machine it runs on (`-march=native` without AVX-512, the default since",
          "a74e7e7); LIGGGHTS is Debian's package, built for the generic x86-64 target. Earlier comparisons:",
          "2026-12-13 08:43 UTC (a32932e, generic x86-64 build) 1.27 (1 thread) and 1.29 (2 threads);",
          "2026-12-14 00:50 UTC (a74e7e7) 1.63 and 1.40; 2026-12-14 05:08 UTC (052a8fe, the run just before",
          "this one) 1.73 and 2.37, with LIGGGHTS at 5.37 and 7.70 M (its 2-process loops 16.5, 22.8, 23.1 s) and",
          "cfddem at 9.30 and 18.24 M. Since 052a8fe the thread split weighs touching pairs.", ""]
scal = []
for scale in sorted({r["scale"] for r in dem}):
    one, two = ours(scale, 1, True), ours(scale, 2, True)
    if one and two:
        scal.append(f"{two['particle_steps_per_second'] / one['particle_steps_per_second']:.2f} at {one['particles']:,}")
if 1 in lig_med and 2 in lig_med:
    lines.append(f"Two threads scale our loop (history on) by {', '.join(scal)} particles; two LIGGGHTS processes "
                 f"scale by {lig_med[2][0] / lig_med[1][0]:.2f}.")
    lines.append("")
open(os.path.join(here, "throughput.md"), "w").write("\n".join(lines))

dat = os.path.join(here, ".throughput.dat")
with open(dat, "w") as f:
    for i, np_ in enumerate(sorted(lig_med)):
        r = ours(1.0, np_, True)
        f.write(f"{np_} {lig_med[np_][0]/1e6:.3f} {r['particle_steps_per_second']/1e6 if r else 0:.3f}\n")
gp = f"""set terminal pngcairo size 800,500
set output '{os.path.join(here, "throughput.png")}'
set title 'Settled reference bed, 17,560 spheres, tangential history'
set ylabel 'million particle-steps per second'
set xlabel 'MPI processes (LIGGGHTS) / OpenMP threads (cfddem)'
set style data histograms
set style fill solid 0.8
set boxwidth 0.8
set yrange [0:*]
set key top left
plot '{dat}' using 2:xtic(1) title 'LIGGGHTS 3.8', '' using 3 title 'cfddem'
"""
subprocess.run(["gnuplot"], input=gp, text=True, check=True)
os.remove(dat)
print("\n".join(lines))
