"""The scenes of the one-step check of gas.simple.intermediate_pressure_tolerance: the reference bed's
resolved scene (RESOLVED, the scene of the state the runs start from, t = 1 s) run 0.02 s (200 fluid
steps) with the series written every step, at the default (every p' solve to 1e-10), at looser
intermediate p' tolerances, and at tighter SIMPLE residual tolerances (the size of the error the
default residual tolerance 1e-3 already accepts).
Usage: python3 one_step_scenes.py RESOLVED OUT_DIR  (writes OUT_DIR/<name>.json)"""
import copy
import json
import sys

VARIANTS = {
    "default": {},
    "intermediate_1e-2": {"intermediate_pressure_tolerance": 1e-2},
    "intermediate_1e-1": {"intermediate_pressure_tolerance": 1e-1},
    "residual_1e-4": {"residual_tolerance": 1e-4},
    "residual_1e-6": {"residual_tolerance": 1e-6},
}


def main():
    resolved, out = sys.argv[1], sys.argv[2]
    base = json.load(open(resolved))
    start = base["time"]["duration"]
    for name, simple in VARIANTS.items():
        s = copy.deepcopy(base)
        s["time"] = {"duration": round(start + 0.02, 10)}
        s["statistics"] = {"window": [start, round(start + 0.02, 10)]}
        s["output"] = {"series_every": 1, "vtk_every": 0, "checkpoint_every": 0}
        s["gas"]["simple"].update(simple)
        json.dump(s, open(f"{out}/{name}.json", "w"), indent=1)


if __name__ == "__main__":
    main()
