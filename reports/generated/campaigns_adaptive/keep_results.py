"""Copy the finished runs of a campaign folder into git-sized results that cfddem-report still reads.

Usage: python3 keep_results.py CAMPAIGN_DIR DEST_DIR [PROFILE ...]
       python3 keep_results.py --in-progress CAMPAIGN_DIR DEST_DIR [PROFILE ...]
Keeps campaign.json and, per profile, plan.json, refinement.json and the a-priori check; per finished
run (<profile>/runs/<id>/) every .json and .txt file (summary, resolved and staged scene, run.json, the
log), the probe lines' and planes' time averages (line_*.csv, plane_*.csv, small) and series.csv cut to the columns the report reads from it (time, pressure_z5mm, pressure_z45mm,
pressure_point0, voidage_point0) plus psi_m and bed_height for the figures, every row, 7 significant
digits: the statistics the report takes from summary.json are the solver's, from the full series;
those it recomputes from series.csv (the frequency, the intervals, the 99.5 % quantile) change by the
rounding only. Checkpoints, states and VTK files are left out. A run already kept is copied again.

--in-progress keeps instead what the runs still in staging have finished: for an adaptive run that
has read its targets at least once (adaptive_progress.json), its series up to that reading's end,
the progress file, its log and scenes, under <profile>/in_progress/<id>/ with in_progress.json
saying up to which simulated time. cfddem-report tables them as runs under way, over their window to
that time, and no verdict reads them (they are not finished runs); they keep the seconds a session computed when the machine, and the run's state, may not outlive it.
"""
import csv
import json
import os
import shutil
import sys

COLUMNS = ["time", "pressure_z5mm", "pressure_z45mm", "pressure_point0", "voidage_point0", "psi_m", "bed_height"]


def trim_series(src, dst, until=None):
    with open(src, newline="") as f, open(dst, "w", newline="") as g:
        rows = csv.DictReader(f)
        kept = [c for c in COLUMNS if c in rows.fieldnames]
        out = csv.writer(g, lineterminator="\n")
        out.writerow(kept)
        for r in rows:
            if until is not None and float(r["time"]) > until + 1e-9:
                break
            out.writerow([r["time"] if c == "time" else f"{float(r[c]):.7g}" for c in kept])


def keep_run(src, dst):
    os.makedirs(dst, exist_ok=True)
    for name in sorted(os.listdir(src)):
        path = os.path.join(src, name)
        if name == "series.csv":
            trim_series(path, os.path.join(dst, name))
        elif os.path.isfile(path) and (name.endswith((".json", ".txt")) or
                                       (name.startswith(("line_", "plane_")) and name.endswith(".csv"))):
            shutil.copy2(path, os.path.join(dst, name))


def keep_in_progress(src, dst):
    """The finished part of a staging run; False when it has read no targets yet."""
    progress = os.path.join(src, "adaptive_progress.json")
    if not os.path.isfile(progress):
        return False
    with open(progress) as f:
        until = json.load(f)["window"][1]
    os.makedirs(dst, exist_ok=True)
    trim_series(os.path.join(src, "series.csv"), os.path.join(dst, "series.csv"), until)
    for name in ("adaptive_progress.json", "log.txt", "scene.json", "resolved_scene.json", "continued_from.json"):
        if os.path.isfile(os.path.join(src, name)):
            shutil.copy2(os.path.join(src, name), os.path.join(dst, name))
    with open(os.path.join(dst, "in_progress.json"), "w") as f:
        json.dump({"series_until": until, "staging": os.path.abspath(src),
                   "note": "a run still going on: its series up to the end its targets were last read at; "
                           "resolved_scene.json is the segment it was running, not this end"}, f, indent=2)
        f.write("\n")
    return True


def main_in_progress(src, dst, profiles):
    for profile in profiles:
        staging = os.path.join(src, profile, "staging")
        for folder in sorted(os.listdir(staging)) if os.path.isdir(staging) else []:
            run = folder.rsplit(".", 1)[0]
            if keep_in_progress(os.path.join(staging, folder), os.path.join(dst, profile, "in_progress", run)):
                print(f"kept {profile}/in_progress/{run} (in progress)")


def main():
    if sys.argv[1] == "--in-progress":
        src, dst = sys.argv[2], sys.argv[3]
        profiles = sys.argv[4:] or [p for p in os.listdir(src) if os.path.isdir(os.path.join(src, p))]
        main_in_progress(src, dst, profiles)
        return
    src, dst = sys.argv[1], sys.argv[2]
    profiles = sys.argv[3:] or [p for p in os.listdir(src) if os.path.isdir(os.path.join(src, p))]
    os.makedirs(dst, exist_ok=True)
    shutil.copy2(os.path.join(src, "campaign.json"), os.path.join(dst, "campaign.json"))
    for profile in profiles:
        for name in os.listdir(os.path.join(src, profile)):
            if name.endswith(".json"):
                os.makedirs(os.path.join(dst, profile), exist_ok=True)
                shutil.copy2(os.path.join(src, profile, name), os.path.join(dst, profile, name))
        runs = os.path.join(src, profile, "runs")
        for run in sorted(os.listdir(runs)) if os.path.isdir(runs) else []:
            keep_run(os.path.join(runs, run), os.path.join(dst, profile, "runs", run))
            print(f"kept {profile}/runs/{run}")


if __name__ == "__main__":
    main()
