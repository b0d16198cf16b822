"""Medians over rounds of run_bench.sh's records, with each looser intermediate p' tolerance's ratio
to every solve at 1e-10 (the default before 1e-2) of the same record, taken round by round (side by side in one
process) and then the median.

Usage: python3 summarize.py DIR
Reads DIR/{reference,lower}_r*.json, prints a Markdown table, writes DIR/intermediate_pressure.json.
Every round of a record must end on the same particles (end_particles_crc32), or the script stops.
"""
import glob
import json
import os
import statistics
import sys

DEFAULT = 1e-10


def main():
    folder = sys.argv[1]
    records = {}
    for path in sorted(glob.glob(os.path.join(folder, "*_r*.json"))):
        kind, round_ = os.path.basename(path)[:-5].split("_r")
        for r in json.load(open(path)):
            key = (kind, r["threads"], r["intermediate_pressure_tolerance"])
            records.setdefault(key, {})[int(round_)] = r
    out = []
    for (kind, threads, tol), rounds in sorted(records.items(), key=lambda kv: (kv[0][0], -kv[0][1], kv[0][2])):
        crcs = {r["end_particles_crc32"] for r in rounds.values()}
        if len(crcs) != 1:
            sys.exit(f"{kind} {threads} {tol}: the rounds end on different particles {sorted(crcs)}")
        base = records[(kind, threads, DEFAULT)]
        walls = [r["wall_seconds_per_simulated_second"] for r in rounds.values()]
        med = lambda field: statistics.median(r[field] for r in rounds.values())
        out.append({"set": kind, "threads": threads, "intermediate_pressure_tolerance": tol,
                    "cells": next(iter(rounds.values()))["cells"], "rounds": len(rounds),
                    "wall_seconds_per_simulated_second": statistics.median(walls), "range": [min(walls), max(walls)],
                    "gas": med("gas"), "dem": med("dem"),
                    "simple_iterations_per_step": med("simple_iterations_per_step"),
                    "pressure_solver_iterations_per_step": med("pressure_solver_iterations_per_step"),
                    "mean_abs_psi_m": med("mean_abs_psi_m"), "max_abs_psi_m": med("max_abs_psi_m"),
                    "wall_ratio_to_default": statistics.median(
                        rounds[n]["wall_seconds_per_simulated_second"] / base[n]["wall_seconds_per_simulated_second"]
                        for n in rounds),
                    "gas_ratio_to_default": statistics.median(rounds[n]["gas"] / base[n]["gas"] for n in rounds),
                    "end_particles_crc32": crcs.pop()})
    print("| record | cells | threads | intermediate p' tol. | wall s / sim. s (range) | gas | DEM | SIMPLE it./step "
          "| p' CG it./step | mean abs psi_m | wall / default | gas / default |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for o in out:
        lo, hi = o["range"]
        print(f"| {o['set']} | {'x'.join(str(c) for c in o['cells'])} | {o['threads']} | "
              f"{o['intermediate_pressure_tolerance']:g} | {o['wall_seconds_per_simulated_second']:.0f} ({lo:.0f}-{hi:.0f}) | "
              f"{o['gas']:.0f} | {o['dem']:.0f} | {o['simple_iterations_per_step']:.2f} | "
              f"{o['pressure_solver_iterations_per_step']:.2f} | {o['mean_abs_psi_m']:.2e} | "
              f"{o['wall_ratio_to_default']:.2f} | {o['gas_ratio_to_default']:.2f} |")
    json.dump(out, open(os.path.join(folder, "intermediate_pressure.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
