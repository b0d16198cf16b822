"""One-step error of the SIMPLE tolerance: the same 1 s state of the reference bed advanced 0.02 s
(200 fluid steps) at each tolerance; differences of p(5 mm) and p(45 mm) from the tightest run at
chosen steps. Usage: python3 one_step_error.py (in this folder; reads one_step/<tol>/series.csv).
The first step's difference is the tolerance's own error; later ones grow by the bed's chaos
(particle collisions amplify any difference), whatever the tolerance."""
import csv
import json

TOLERANCES = ["1e-3", "1e-4", "1e-5", "1e-6"]
STEPS = [1, 10, 50, 100, 200]


def main():
    runs = {t: list(csv.DictReader(open(f"one_step/{t}/series.csv"))) for t in TOLERANCES}
    ref = runs[TOLERANCES[-1]]
    out = {"reference": TOLERANCES[-1], "steps": STEPS, "p5_difference_pa": {}, "p45_difference_pa": {},
           "iterations_per_step": {}}
    for t in TOLERANCES[:-1]:
        out["p5_difference_pa"][t] = [float(runs[t][s - 1]["pressure_z5mm"]) - float(ref[s - 1]["pressure_z5mm"])
                                      for s in STEPS]
        out["p45_difference_pa"][t] = [float(runs[t][s - 1]["pressure_z45mm"]) - float(ref[s - 1]["pressure_z45mm"])
                                       for s in STEPS]
    for t in TOLERANCES:
        it = [float(r["simple_iterations"]) for r in runs[t]]
        out["iterations_per_step"][t] = sum(it) / len(it)
    json.dump(out, open("one_step_error.json", "w"), indent=1)
    print("| tolerance | SIMPLE it./step | " + " | ".join(f"dp5 after {s} steps, Pa" for s in STEPS) + " |")
    print("|---|---|" + "---|" * len(STEPS))
    for t in TOLERANCES:
        diffs = out["p5_difference_pa"].get(t)
        cells = [f"{d:+.1e}" for d in diffs] if diffs else ["(reference)"] * len(STEPS)
        print(f"| {t} | {out['iterations_per_step'][t]:.1f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
