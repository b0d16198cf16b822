"""The 10 s reference run at the final default settings against the first 10 s run.

Usage: python3 compare_10s.py CFDDEM_STUDY NEW_SERIES.csv OLD_SERIES.csv NEW_SUMMARY.json OLD_SUMMARY.json
                              [OUT.json [OLD_LABEL]]
Prints a Markdown table and writes OUT.json (default: compare_10s.json beside this script); OLD_LABEL
heads the older run's column (default "first 10 s run"). Every statistic is over 5-10 s,
from `cfddem-study analyze --window 5:10` (mean and SD with one standard error from the integrated
autocorrelation time, the dominant frequency of p(45 mm) from 4 Hann segments; README "cfddem-study
analyze"); wall times and SIMPLE iterations come from the runs' summary.json.
"""
import json
import os
import subprocess
import sys

COLUMNS = ["pressure_z5mm", "pressure_z45mm", "bed_height", "psi_m", "simple_iterations"]


def analyze(study, series):
    args = [study, "analyze", series, "--window", "5:10", "--json"] + sum((["--column", c] for c in COLUMNS), [])
    out = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    return {c["name"]: c for c in out["columns"]}


def figures(stats, summary):
    p5, p45, h = stats["pressure_z5mm"], stats["pressure_z45mm"], stats["bed_height"]
    return {
        "p5_mean": (p5["mean"]["value"], p5["mean"]["standard_error"]),
        "p45_sd": (p45["sd"]["value"], p45["sd"]["standard_error"]),
        "p45_frequency": (p45["dominant_frequency"]["estimate"]["value"], p45["dominant_frequency"]["estimate"]["standard_error"]),
        "bed_height_mm": (1e3 * h["mean"]["value"], 1e3 * h["mean"]["standard_error"]),
        "psi_m_max": stats["psi_m"]["max"],
        "simple_iterations": summary["simple_iterations_per_step"],
        "wall_seconds": summary["wall_seconds"],
        "wall_seconds_by_part": summary["wall_seconds_by_part"],
        "commit": summary.get("commit", "?"),
    }


def main():
    study, new_series, old_series, new_summary, old_summary = sys.argv[1:6]
    out = sys.argv[6] if len(sys.argv) > 6 else os.path.join(os.path.dirname(__file__), "compare_10s.json")
    old_label = sys.argv[7] if len(sys.argv) > 7 else "first 10 s run"
    new = figures(analyze(study, new_series), json.load(open(new_summary)))
    old = figures(analyze(study, old_series), json.load(open(old_summary)))
    rows = [("mean p(5 mm), Pa", "p5_mean"), ("SD p(45 mm), Pa", "p45_sd"), ("f p(45 mm), Hz", "p45_frequency"),
            ("bed height, mm", "bed_height_mm")]
    print(f"| 5-10 s | {old_label} | this run | difference / combined SE |")
    print("|---|---|---|---|")
    for label, key in rows:
        (a, sa), (b, sb) = old[key], new[key]
        print(f"| {label} | {a:.4g} +- {sa:.2g} | {b:.4g} +- {sb:.2g} | {(b - a) / (sa * sa + sb * sb) ** 0.5:+.2f} |")
    print(f"| psi_m, max | {old['psi_m_max']:.2g} | {new['psi_m_max']:.2g} | |")
    print(f"| SIMPLE iterations per step | {old['simple_iterations']:.2f} | {new['simple_iterations']:.2f} | |")
    print(f"| wall time, s | {old['wall_seconds']:.0f} | {new['wall_seconds']:.0f} | |")
    json.dump({"first_10s_run" if len(sys.argv) <= 7 else old_label: old, "this_run": new}, open(out, "w"), indent=1)


if __name__ == "__main__":
    main()
