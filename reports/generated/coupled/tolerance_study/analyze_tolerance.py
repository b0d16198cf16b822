"""Tolerance study of the reference bed: statistics with batch-means uncertainty per run.

Usage: python3 analyze_tolerance.py OUT_DIR LABEL=RUN_DIR [LABEL=RUN_DIR ...]
Each RUN_DIR holds a finished cfddem run (series.csv, summary.json). Writes OUT_DIR/tolerance_study.json,
OUT_DIR/tolerance_study.md (the table) and OUT_DIR/tolerance_study.dat (the figure's data). The first
LABEL is the reference (the tightest tolerance) that the others are compared with.

Uncertainties are one standard error from batch means: the statistics window is cut into B equal
batches (B = 4 of 0.5 s over 2 s, each longer than the bed's bubble period of about 0.4 s), the
statistic is computed per batch and its standard error is SD(batch values) / sqrt(B). The dominant
frequency of p(45 mm) is the rate of upward crossings of the mean by the signal smoothed over 0.05 s,
with a Schmitt trigger at +-0.25 SD so that noise does not count; its standard error is that of the mean
period between crossings. A maximum (psi_m) grows with the window and is reported as it is.
Pure Python (no numpy): the report can be checked on any machine.
"""
import csv
import json
import math
import os
import sys

BATCHES = 4


def read_series(run):
    rows = list(csv.DictReader(open(os.path.join(run, "series.csv"))))
    summary = json.load(open(os.path.join(run, "summary.json")))
    t0, t1 = summary["statistics_window"]
    rows = [r for r in rows if t0 <= float(r["time"]) <= t1]
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return cols, summary, (t0, t1)


def batches(t, v, window, count=BATCHES):
    t0, t1 = window
    width = (t1 - t0) / count
    out = [[] for _ in range(count)]
    for x, y in zip(t, v):
        out[min(int((x - t0) / width), count - 1)].append(y)
    return out


def mean(v):
    return sum(v) / len(v)


def sd(v):
    m = mean(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))


def batch_stat(t, v, window, stat):
    per = [stat(b) for b in batches(t, v, window)]
    return stat(v), sd(per) / math.sqrt(len(per))


def smooth(t, v, width=0.05):
    dt = (t[-1] - t[0]) / (len(t) - 1)
    half = max(1, int(round(width / dt / 2)))
    out = []
    for k in range(len(v)):
        seg = v[max(0, k - half): k + half + 1]
        out.append(sum(seg) / len(seg))
    return out


def crossing_frequency(t, v):
    s = smooth(t, v)
    m, h = mean(s), 0.25 * sd(s)
    armed, crossings = False, []
    for k in range(1, len(s)):
        if s[k] < m - h:
            armed = True
        elif armed and s[k] > m + h:
            armed = False
            crossings.append(t[k])
    periods = [b - a for a, b in zip(crossings, crossings[1:])]
    if len(periods) < 2:
        return float("nan"), float("nan"), len(crossings)
    p = mean(periods)
    se_p = sd(periods) / math.sqrt(len(periods))
    return 1 / p, se_p / p ** 2, len(crossings)


def analyse(label, run):
    c, summary, window = read_series(run)
    t = c["time"]
    out = {"label": label, "run": run, "commit": summary["commit"], "window": list(window)}
    out["iterations_per_step"] = batch_stat(t, c["simple_iterations"], window, mean)
    out["unconverged_steps"] = summary["unconverged_steps"]
    # simulated_seconds is the end time; a run from another run's state began at initial_state.time.
    # end_time since simulated_seconds became the run's own span (older summaries: the end time)
    span = summary.get("end_time", summary["simulated_seconds"]) - summary.get("initial_state", {}).get("time", 0.0)
    out["simulated_span"] = span
    out["wall_s_per_simulated_s"] = summary["wall_seconds"] / span
    out["gas_wall_s_per_simulated_s"] = summary["wall_seconds_by_part"].get("gas", float("nan")) / span
    out["p5_mean"] = batch_stat(t, c["pressure_z5mm"], window, mean)
    out["p45_sd"] = batch_stat(t, c["pressure_z45mm"], window, sd)
    out["p45_frequency"] = crossing_frequency(t, c["pressure_z45mm"])[:2]
    out["bed_height_mean"] = batch_stat(t, c["bed_height"], window, mean)
    out["psi_m_max"] = max(c["psi_m"])
    imbalance = c.get("interphase_imbalance", [float("nan")] * len(t))  # absent before 7eb2643
    out["interphase_imbalance_mean"] = batch_stat(t, imbalance, window, mean)
    out["interphase_imbalance_max"] = max(imbalance)
    return out


KEYS = [("iterations_per_step", "SIMPLE it./step", "{:.2f}"), ("p5_mean", "mean p(5 mm), Pa", "{:.1f}"),
        ("p45_sd", "SD p(45 mm), Pa", "{:.1f}"), ("p45_frequency", "f p(45 mm), Hz", "{:.2f}"),
        ("bed_height_mean", "bed height, mm", "{:.1f}"),
        ("interphase_imbalance_mean", "interphase imbalance", "{:.2e}")]


def cell(value, fmt, scale=1.0):
    if isinstance(value, (list, tuple)):
        return (fmt + " +- " + fmt).format(value[0] * scale, value[1] * scale)
    return fmt.format(value * scale)


def within(run, ref, key):
    """|difference| against the combined standard error of the two runs."""
    (a, sa), (b, sb) = run[key], ref[key]
    return abs(a - b) / math.hypot(sa, sb)


def main():
    out_dir, pairs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
    runs = [analyse(label, run) for label, run in pairs]
    ref = runs[0]
    for r in runs:
        r["distance_to_reference_in_combined_se"] = {k: within(r, ref, k) for k in
                                                     ("p5_mean", "p45_sd", "p45_frequency", "bed_height_mean")}
    os.makedirs(out_dir, exist_ok=True)
    json.dump({"batches": BATCHES, "reference": ref["label"], "runs": runs},
              open(os.path.join(out_dir, "tolerance_study.json"), "w"), indent=1)
    head = ["tolerance", "wall s / sim. s", "unconverged"] + [k[1] for k in KEYS] + ["psi_m max",
                                                                                      "imbalance max"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in runs:
        row = [r["label"], "{:.0f}".format(r["wall_s_per_simulated_s"]), str(r["unconverged_steps"])]
        for key, _, fmt in KEYS:
            row.append(cell(r[key], fmt, 1000.0 if key == "bed_height_mean" else 1.0))
        row += ["{:.1e}".format(r["psi_m_max"]), "{:.2e}".format(r["interphase_imbalance_max"])]
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    lines.append("Distance to the reference (" + ref["label"] + ") in combined standard errors:")
    lines.append("")
    lines.append("| tolerance | mean p(5 mm) | SD p(45 mm) | f p(45 mm) | bed height |")
    lines.append("|---|---|---|---|---|")
    for r in runs[1:]:
        d = r["distance_to_reference_in_combined_se"]
        lines.append("| {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |".format(
            r["label"], d["p5_mean"], d["p45_sd"], d["p45_frequency"], d["bed_height_mean"]))
    open(os.path.join(out_dir, "tolerance_study.md"), "w").write("\n".join(lines) + "\n")
    with open(os.path.join(out_dir, "tolerance_study.dat"), "w") as f:
        f.write("# label wall_s_per_s p5 p5_se p45sd p45sd_se freq freq_se iterations\n")
        for r in runs:
            f.write("{} {:.1f} {:.3f} {:.3f} {:.3f} {:.3f} {:.4f} {:.4f} {:.3f}\n".format(
                r["label"], r["wall_s_per_simulated_s"], *r["p5_mean"], *r["p45_sd"], *r["p45_frequency"],
                r["iterations_per_step"][0]))


if __name__ == "__main__":
    main()
