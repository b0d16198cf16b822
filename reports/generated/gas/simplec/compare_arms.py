"""Paired SIMPLE / SIMPLEC arms started from one bubbling state: are their statistics the same?

Usage: python3 compare_arms.py OUT.json LABEL=SIMPLE_ANALYSIS.json,SIMPLEC_ANALYSIS.json [...]
Each ANALYSIS.json is `cfddem-study analyze SERIES.csv --window A:B --json` of one arm over the same
window (columns pressure_z5mm, pressure_z45mm, bed_height, psi_m, simple_iterations). Per pair it
writes the statistics of both arms with their 95 % intervals (autocorrelation-aware, studies/signal/)
and, per statistic, the difference over its combined half-width sqrt(h1^2 + h2^2): |z| < 1 means the
arms agree inside their sampling uncertainty. The two arms share their first instant, so over a short
window they are positively correlated and the combined half-width is conservative.
Pure Python: checkable on any machine.
"""
import json
import math
import sys

STATISTICS = [  # (label, column, statistic)
    ("mean p(5 mm) [Pa]", "pressure_z5mm", "mean"),
    ("SD p(45 mm) [Pa]", "pressure_z45mm", "sd"),
    ("f p(45 mm) [Hz]", "pressure_z45mm", "dominant_frequency"),
    ("mean bed height [m]", "bed_height", "mean"),
]


def column(analysis, name):
    return next(c for c in analysis["columns"] if c["name"] == name)


def estimate(col, stat):
    s = col[stat]
    return s.get("estimate", s)


def compare(simple, simplec):
    rows = []
    for label, name, stat in STATISTICS:
        a, b = estimate(column(simple, name), stat), estimate(column(simplec, name), stat)
        combined = math.hypot(a["half_width"], b["half_width"])
        rows.append({"statistic": label, "simple": [a["value"], a["half_width"]],
                     "simplec": [b["value"], b["half_width"]],
                     "z": (b["value"] - a["value"]) / combined if combined > 0 else float("nan")})
    for label, name in (("psi_m max", "psi_m"),):
        rows.append({"statistic": label, "simple": [column(simple, name)["max"], None],
                     "simplec": [column(simplec, name)["max"], None], "z": None})
    iters = [column(x, "simple_iterations")["mean"]["value"] for x in (simple, simplec)]
    return {"rows": rows, "iterations_per_step": iters}


def main():
    out = {}
    for arg in sys.argv[2:]:
        label, files = arg.split("=", 1)
        a, b = (json.load(open(f)) for f in files.split(","))
        out[label] = compare(a, b)
    json.dump(out, open(sys.argv[1], "w"), indent=2)
    for label, r in out.items():
        print(f"## {label}: {r['iterations_per_step'][0]:.2f} vs {r['iterations_per_step'][1]:.2f} iterations per step")
        print("| statistic | SIMPLE | SIMPLEC | z |\n|---|---|---|---|")
        for row in r["rows"]:
            f = lambda v: f"{v[0]:.4g}" + (f" +- {v[1]:.2g}" if v[1] is not None else "")
            z = "" if row["z"] is None else f"{row['z']:+.2f}"
            print(f"| {row['statistic']} | {f(row['simple'])} | {f(row['simplec'])} | {z} |")
        print()


if __name__ == "__main__":
    main()
