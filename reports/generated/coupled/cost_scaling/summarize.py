"""Medians over rounds of the cost-growth records (run_scaling.sh), and how the cost grows.

Usage: python3 summarize.py DIR
Reads DIR/grid_*_r*.json and DIR/particles_r*.json; prints two Markdown tables (the grid at fixed
particles, the particles with their cells) of the medians, the rounds' range, the ratio to the
reference record (26x2x140, or scale 1) of the same method and threads, and the log-log slope of the
cost against the cells (or particles): 1 is linear. The gas is also given per cell and SIMPLE
iteration (microseconds), which separates a dearer iteration from more iterations. Every round of a
record must end on the same particles (end_particles_crc32), or the rounds did not compute the same
thing and the script stops. Writes DIR/cost_scaling.json.
"""
import glob
import json
import math
import os
import statistics
import sys

PARTS = ["dem", "void_fraction", "gas", "coupling"]


def medians(paths, key):
    groups = {}
    for path in paths:
        for r in json.load(open(path)):
            groups.setdefault(key(r), []).append(r)
    out = {}
    for k, rs in groups.items():
        crcs = {r["end_particles_crc32"] for r in rs}
        if len(crcs) != 1:
            sys.exit(f"{k}: the rounds end on different particles {sorted(crcs)}")
        walls = [r["wall_seconds_per_simulated_second"] for r in rs]
        ncells = math.prod(rs[0]["cells"])
        its = statistics.median(r["simple_iterations_per_step"] for r in rs)
        m = {"cells": rs[0]["cells"], "cell_count": ncells, "particles": rs[0]["particles"],
             "cell_to_particle": rs[0]["cell_to_particle"], "method": rs[0]["method"], "threads": rs[0]["threads"],
             "rounds": len(rs), "wall_seconds_per_simulated_second": statistics.median(walls),
             "range": [min(walls), max(walls)], **{p: statistics.median(r[p] for r in rs) for p in PARTS},
             "simple_iterations_per_step": its, "fluid_steps": rs[0]["fluid_steps"],
             "untimed_steps": rs[0]["untimed_steps"], "start_time": rs[0]["start_time"],
             "end_particles_crc32": crcs.pop()}
        steps_per_s = rs[0]["fluid_steps"] / rs[0]["simulated_seconds"]
        m["gas_us_per_cell_iteration"] = 1e6 * m["gas"] / (steps_per_s * its * ncells)
        out[k] = m
    return out


def slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = statistics.mean(lx), statistics.mean(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def table(title, records, size, base_of):
    print(f"\n{title}\n")
    print("| cells (S_c/d_p) | particles | method | threads | wall s / sim. s (range) | DEM | void fraction | gas | coupling | SIMPLE it./step | gas us / cell it. | / reference |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for m in sorted(records.values(), key=lambda m: (m["method"], -m["threads"], size(m))):
        base = base_of(m)
        m["ratio_to_reference"] = m["wall_seconds_per_simulated_second"] / base["wall_seconds_per_simulated_second"]
        lo, hi = m["range"]
        print(f"| {'x'.join(map(str, m['cells']))} ({m['cell_to_particle']:.2f}) | {m['particles']:,} | {m['method']} | "
              f"{m['threads']} | {m['wall_seconds_per_simulated_second']:.0f} ({lo:.0f}-{hi:.0f}) | {m['dem']:.0f} | "
              f"{m['void_fraction']:.1f} | {m['gas']:.0f} | {m['coupling']:.0f} | {m['simple_iterations_per_step']:.2f} | "
              f"{m['gas_us_per_cell_iteration']:.2f} | {m['ratio_to_reference']:.2f} |")
    slopes = []
    for (method, threads) in sorted({(m["method"], m["threads"]) for m in records.values()}):
        ms = sorted((m for m in records.values() if m["method"] == method and m["threads"] == threads), key=size)
        s = {part: slope([size(m) for m in ms], [m[part] for m in ms])
             for part in ["wall_seconds_per_simulated_second", "dem", "gas", "gas_us_per_cell_iteration",
                          "simple_iterations_per_step"]}
        slopes.append({"method": method, "threads": threads, **s})
        print(f"\n{method}, {threads} threads: log-log slope of wall time {s['wall_seconds_per_simulated_second']:.2f}, "
              f"DEM {s['dem']:.2f}, gas {s['gas']:.2f} (per cell and iteration {s['gas_us_per_cell_iteration']:.2f}, "
              f"iterations {s['simple_iterations_per_step']:.2f})")
    return slopes


def main():
    folder = sys.argv[1]
    grid = medians(sorted(glob.glob(os.path.join(folder, "grid_*_r*.json"))), lambda r: (tuple(r["cells"]), r["threads"]))
    bed = medians(sorted(glob.glob(os.path.join(folder, "particles_r*.json"))),
                  lambda r: (r["scale"], r["method"], r["threads"]))
    grid_slopes = table("Grid at fixed particles (the bubbling bed's particles at t = 1 s): slopes against the cells", grid,
                        lambda m: m["cell_count"], lambda m: grid[((26, 2, 140), m["threads"])])
    by_scale = {k: v for k, v in bed.items()}
    bed_slopes = table("Particles with their cells (the settled bed): slopes against the particles", bed,
                       lambda m: m["particles"], lambda m: next(v for (s, me, t), v in by_scale.items()
                                                              if s == 1.0 and me == m["method"] and t == m["threads"]))
    json.dump({"grid": list(grid.values()), "grid_slopes": grid_slopes, "particles": list(bed.values()),
               "particle_slopes": bed_slopes}, open(os.path.join(folder, "cost_scaling.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
