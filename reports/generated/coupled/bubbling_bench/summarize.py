"""Medians over rounds of the bubbling records of cfddem-bench coupled (run_bench.sh).

Usage: python3 summarize.py DIR
Reads DIR/{reference,transfer,lower}_r*.json, prints a Markdown table of the medians (wall s per
simulated s and its split by part, SIMPLE iterations per step, the rounds' range) with each record's
ratio to the reference grid's exact record on two threads, and writes DIR/bubbling_bench.json.
A record is named by its set, method and threads; every round of a record must end on the same
particles (end_particles_crc32), or the rounds did not compute the same thing and the script stops.
"""
import glob
import json
import os
import statistics
import sys

PARTS = ["dem", "void_fraction", "gas", "coupling"]


def main():
    folder = sys.argv[1]
    records = {}
    for path in sorted(glob.glob(os.path.join(folder, "*_r*.json"))):
        kind = os.path.basename(path).split("_r")[0]
        for r in json.load(open(path)):
            records.setdefault((kind, r["method"], r["threads"]), []).append(r)
    out = []
    for (kind, method, threads), rs in records.items():
        crcs = {r["end_particles_crc32"] for r in rs}
        if len(crcs) != 1:
            sys.exit(f"{kind} {method} {threads}: the rounds end on different particles {sorted(crcs)}")
        walls = [r["wall_seconds_per_simulated_second"] for r in rs]
        out.append({"set": kind, "method": method, "threads": threads, "cells": rs[0]["cells"],
                    "cell_to_particle": rs[0]["cell_to_particle"], "rounds": len(rs),
                    "wall_seconds_per_simulated_second": statistics.median(walls), "range": [min(walls), max(walls)],
                    **{p: statistics.median(r[p] for r in rs) for p in PARTS},
                    "simple_iterations_per_step": statistics.median(r["simple_iterations_per_step"] for r in rs),
                    "fluid_steps": rs[0]["fluid_steps"], "untimed_steps": rs[0]["untimed_steps"],
                    "start_time": rs[0]["start_time"], "end_particles_crc32": crcs.pop()})
    base = next(o for o in out if o["set"] == "reference" and o["method"] == "exact" and o["threads"] == 2)
    print("| record | cells (S_c/d_p) | threads | wall s / sim. s (range) | DEM | void fraction | gas | coupling | SIMPLE it./step | / reference |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for o in out:
        o["ratio_to_reference"] = o["wall_seconds_per_simulated_second"] / base["wall_seconds_per_simulated_second"]
        cells = "x".join(str(c) for c in o["cells"])
        lo, hi = o["range"]
        print(f"| {o['set']} {o['method']} | {cells} ({o['cell_to_particle']:.2f}) | {o['threads']} | "
              f"{o['wall_seconds_per_simulated_second']:.0f} ({lo:.0f}-{hi:.0f}) | {o['dem']:.0f} | {o['void_fraction']:.0f} | "
              f"{o['gas']:.0f} | {o['coupling']:.0f} | {o['simple_iterations_per_step']:.1f} | {o['ratio_to_reference']:.2f} |")
    json.dump(out, open(os.path.join(folder, "bubbling_bench.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
