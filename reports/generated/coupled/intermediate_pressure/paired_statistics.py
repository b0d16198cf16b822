"""The paired check of the intermediate p' tolerance: two runs from one bubbling state, the default
and 1e-2, analysed over the same window by `cfddem-study analyze --json` (95 % intervals). Prints
each statistic's value +- half-width for both runs and their difference over the combined half-width
sqrt(h1^2 + h2^2); writes paired_statistics.json.
Usage: python3 paired_statistics.py DEFAULT_ANALYSIS.json LOOSE_ANALYSIS.json"""
import json
import math
import sys

STATISTICS = [("pressure_z5mm", "mean", "mean p(5 mm), Pa"), ("pressure_z45mm", "mean", "mean p(45 mm), Pa"),
              ("pressure_z45mm", "sd", "SD p(45 mm), Pa"), ("pressure_z45mm", "frequency", "f p(45 mm), Hz"),
              ("bed_height", "mean", "bed height, m"), ("psi_m", "mean", "psi_m, mean")]


def reading(analysis, column, statistic):
    c = next(c for c in analysis["columns"] if c["name"] == column)
    r = c["dominant_frequency"]["estimate"] if statistic == "frequency" else c[statistic]
    return r["value"], r["half_width"]


def main():
    runs = [json.load(open(path)) for path in sys.argv[1:3]]
    rows = []
    print(f"window {runs[0]['window'][0]:g}-{runs[0]['window'][1]:g} s, 95 % intervals")
    print("| statistic | default (1e-10) | intermediate 1e-2 | difference / combined half-width |")
    print("|---|---|---|---|")
    for column, statistic, label in STATISTICS:
        (a, ha), (b, hb) = (reading(r, column, statistic) for r in runs)
        z = (b - a) / math.hypot(ha, hb)
        rows.append({"statistic": label, "default": [a, ha], "intermediate_1e-2": [b, hb], "difference_over_combined": z})
        fmt = (lambda v: f"{v:.3g}") if abs(a) < 1e-2 else (lambda v: f"{v:.4g}")
        print(f"| {label} | {fmt(a)} +- {fmt(ha)} | {fmt(b)} +- {fmt(hb)} | {z:+.2f} |")
    json.dump({"window": runs[0]["window"], "rows": rows}, open("paired_statistics.json", "w"), indent=1)


if __name__ == "__main__":
    main()
