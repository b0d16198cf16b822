#!/usr/bin/env python3
"""Turns `cfddem-bench voidfraction --json` output into the committed table and figure.

usage: make_report.py BENCH.json META.txt   (writes voidfraction_table.md, voidfraction.tsv;
       then `gnuplot voidfraction.gp` draws voidfraction_speed_error.png from the TSV)
"""
import json
import sys

records = json.load(open(sys.argv[1]))
meta = open(sys.argv[2]).read().strip() if len(sys.argv) > 2 else ""
methods = ["pcm", "exact", "satellite", "kernel"]
ratios = sorted({r["cell_to_particle_nominal"] for r in records})
by = {(r["method"], r["cell_to_particle_nominal"], r["threads"]): r for r in records}
threads = sorted({r["threads"] for r in records})
many = threads[-1]

with open("voidfraction.tsv", "w") as tsv:
    # gnuplot data blocks: index 0-3 = pcm, exact, satellite, kernel on 1 thread; 4-7 on all threads
    tsv.write("# method\tS_c/d_p\tthreads\tns_per_particle\tmean_abs_error\tmax_abs_error\tmin_void_fraction\n")
    for t in (1, many):
        for m in methods:
            for x in ratios:
                r = by.get((m, x, t))
                if r:
                    tsv.write(f"{m}\t{r['cell_to_particle']:.4f}\t{t}\t{r['ns_per_particle']:.2f}\t"
                              f"{r['mean_abs_error']:.6e}\t{r['max_abs_error']:.6e}\t{r['min_void_fraction']:.5f}\n")
            tsv.write("\n\n")

first = records[0]
lines = [
    "# Void fraction methods: speed against error (`cfddem-bench voidfraction`)",
    "",
    f"Bed: {first['particles']} spheres of d_p = 1.545 mm, random dense packing in 90 x 8 x "
    f"{first['bed_height_m'] * 1e3:.0f} mm (solid fraction {first['bed_solid_fraction']:.3f}; overlap relaxation, "
    "not a DEM-settled bed) inside the 90 x 8 x 500 mm reference domain. Pseudo-2-D grids: one cell across the "
    "depth, square cells in x-z sized so that S_c = (dx dy dz)^(1/3) is nearest the nominal ratio.",
    "",
    "Errors are of each method's eps field against the exact method's on the same grid: mean |d eps| over the "
    "cells of the packed region, max over all cells; min eps is the lowest eps the method produces (no clamp). "
    f"ns/particle is the median of {first['repeats']} runs of mapping + eps assembly, for 1 and {many} threads.",
    "",
    meta,
    "",
    f"| method | S_c/d_p | grid | ns/particle (1 thread) | ns/particle ({many} threads) | mean abs error | max abs error | min eps | cells/particle |",
    "|---|---|---|---|---|---|---|---|---|",
]
for x in ratios:
    for m in methods:
        one = by.get((m, x, 1))
        if not one:
            continue
        par = by.get((m, x, many), one)
        lines.append(f"| {m} | {one['cell_to_particle']:.2f} | {one['grid']} | {one['ns_per_particle']:.1f} | "
                     f"{par['ns_per_particle']:.1f} | {one['mean_abs_error']:.3e} | {one['max_abs_error']:.3e} | "
                     f"{one['min_void_fraction']:.4f} | {one['cells_per_particle']:.2f} |")
lines += ["", "Figure: `voidfraction_speed_error.png` (left: mean abs eps error against S_c/d_p; right: ns/particle "
          f"against S_c/d_p, solid 1 thread, dashed {many} threads; the exact method is the reference, error 0, so it is "
          "absent on the left)."]
open("voidfraction_table.md", "w").write("\n".join(lines) + "\n")
