"""One-step error of the intermediate p' tolerance beside the SIMPLE residual tolerance's own: the
reference bed's t = 1 s state advanced 0.02 s (200 fluid steps) by each variant of
one_step_scenes.py; differences of p(5 mm) from the tightest run (residual tolerance 1e-6) at
chosen steps, the mean SIMPLE iterations, and |psi_m| and the box's mass-balance error.
Usage: python3 one_step_error.py (in this folder; reads one_step/<variant>/series.csv, writes
one_step_error.json)."""
import csv
import json

VARIANTS = ["default", "intermediate_1e-2", "intermediate_1e-1", "residual_1e-4", "residual_1e-6"]
REFERENCE = "residual_1e-6"
STEPS = [1, 10, 50, 100, 200]


def main():
    runs = {v: list(csv.DictReader(open(f"one_step/{v}/series.csv"))) for v in VARIANTS}
    ref = runs[REFERENCE]
    out = {"reference": REFERENCE, "steps": STEPS, "variants": {}}
    for v in VARIANTS:
        r = runs[v]
        psi = [abs(float(x["psi_m"])) for x in r]
        out["variants"][v] = {
            "p5_difference_pa": [float(r[s - 1]["pressure_z5mm"]) - float(ref[s - 1]["pressure_z5mm"]) for s in STEPS],
            "simple_iterations_per_step": sum(float(x["simple_iterations"]) for x in r) / len(r),
            "mean_abs_psi_m": sum(psi) / len(psi), "max_abs_psi_m": max(psi),
            "max_mass_balance_error": max(abs(float(x["mass_balance_error"])) for x in r)}
    json.dump(out, open("one_step_error.json", "w"), indent=1)
    print("| variant | SIMPLE it./step | " + " | ".join(f"dp5 after {s} steps, Pa" for s in STEPS)
          + " | mean abs psi_m | max mass-balance error |")
    print("|---|---|" + "---|" * len(STEPS) + "---|---|")
    for v in VARIANTS:
        o = out["variants"][v]
        cells = [f"{d:+.1e}" for d in o["p5_difference_pa"]] if v != REFERENCE else ["(reference)"] * len(STEPS)
        print(f"| {v} | {o['simple_iterations_per_step']:.2f} | " + " | ".join(cells)
              + f" | {o['mean_abs_psi_m']:.2e} | {o['max_mass_balance_error']:.1e} |")


if __name__ == "__main__":
    main()
