#!/usr/bin/env python3
"""The paper's Figure 3 from one or more sweeps: phase diagrams in the aspect ratio –
friction plane, one panel per confining pressure, a marker per parameter point showing
its regime (majority of replicas, from the sweep's phase_diagram.csv) and the mean c; a
point none of whose replicas completed (e.g. preparation failed) is a grey cross.

usage: tools/plot_fig3.py DIR [DIR ...] [-o PREFIX]
writes PREFIX.png, PREFIX.svg and PREFIX.csv, the points: pressure, AR, μ, the number of
replicas, the mean c and its standard deviation over them, the regime (default: FIRST_DIR/fig3)

A DIR is a sweep folder or a study folder exported by tools/reproduction.py (summary.csv
and windows.csv, which holds every case's parameters). The cases of all study folders are
pooled before they are grouped, so the replicas of one parameter point found in several
studies (a case shared between figures) count together; docs/reproduction.md builds its
Figure 3 so from the Figure 1, 2 and 4 studies and the rest of the grid.

A sweep without phase_diagram.csv (or given as result files) is classified here from the
cases' /analysis/regime by the same majority rule (ties: regime of the mean c with the
default thresholds of docs/analysis.md).
"""
import argparse
import csv
import math
import os
import statistics
import sys
from collections import Counter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_figures as sf  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

YIELD_MAX_C, HARDENING_MIN_C = 0.25, 1.0  # defaults of analysis/regime.h


def classify(c):
    if not math.isfinite(c):
        return "undetermined"
    return "yielding" if c < YIELD_MAX_C else "hardening" if c > HARDENING_MIN_C else "transitional"


def points_from_cases(cases):
    groups = {}
    for c in cases:
        groups.setdefault((c.pressure, c.aspect_ratio, c.friction), []).append(c)
    points = []
    for (p, ar, mu), reps in groups.items():
        votes = Counter(r.regime for r in reps if r.regime != "undetermined")
        cs = [r.c for r in reps if math.isfinite(r.c)]
        c_mean = sum(cs) / len(cs) if cs else float("nan")
        c_sd = statistics.stdev(cs) if len(cs) > 1 else float("nan")
        top = votes.most_common()
        if top and (len(top) == 1 or top[0][1] > top[1][1]):
            regime = top[0][0]
        else:
            regime = classify(c_mean)
        points.append(dict(pressure=p, aspect_ratio=ar, friction=mu, regime=regime, c_mean=c_mean,
                           c_sd=c_sd, replicas=len(reps)))
    return points


class StudyCase:
    """A completed case of an exported study folder: its parameters from windows.csv, its c
    and regime (the analysis default) from summary.csv."""

    def __init__(self, summary, window):
        self.pressure = float(window["confining_pressure"])
        self.aspect_ratio = float(window["aspect_ratio"])
        self.friction = float(window["friction"])
        self.c = float(summary["power_law_c"])
        self.regime = summary["regime"]


def is_study(folder):
    return os.path.exists(os.path.join(folder, "windows.csv"))


def study_cases(folder):
    summary = {r["case"]: r for r in sf.read_csv(os.path.join(folder, "summary.csv"))}
    windows = sf.read_csv(os.path.join(folder, "windows.csv"))
    if windows and "confining_pressure" not in windows[0]:
        raise SystemExit("plot_fig3: {} was exported without the case parameters; export it "
                         "again with tools/reproduction.py".format(folder))
    return [StudyCase(summary[w["case"]], w) for w in windows]


def points_from_sweep(folder):
    cases = sf.load_cases([folder])
    table = os.path.join(folder, "phase_diagram.csv")
    if not os.path.exists(table):
        return points_from_cases(cases)
    # Parameters not varied in the sweep are the same for every case: take them from one.
    common = dict(pressure=cases[0].pressure if cases else float("nan"),
                  aspect_ratio=cases[0].aspect_ratio if cases else float("nan"),
                  friction=cases[0].friction if cases else float("nan"))
    points = []
    for row in sf.read_csv(table):
        pt = dict(common)
        for key, column in (("aspect_ratio", "fibers.aspect_ratio"), ("friction", "contact.friction"),
                            ("pressure", "triaxial.confining_pressure")):
            if column in row:
                pt[key] = float(row[column])
        pt["regime"] = row["regime"] if row.get("completed", "1") != "0" else "no completed run"
        pt["c_mean"] = float(row["power_law_c_mean"])
        points.append(pt)
    return points


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+")
    p.add_argument("-o", "--output")
    a = p.parse_args()
    points, loose, pooled = [], [], []
    for item in a.inputs:
        if os.path.isdir(item) and is_study(item):
            pooled += study_cases(item)
        elif os.path.isdir(item):
            points += points_from_sweep(item)
        else:
            loose.append(item)
    if loose:
        points += points_from_cases(sf.load_cases(loose))
    if pooled:
        points += points_from_cases(pooled)
    if not points:
        sys.stderr.write("plot_fig3: no phase-diagram points in {}\n".format(" ".join(a.inputs)))
        return 2
    pressures = sorted({pt["pressure"] for pt in points})
    fig, axes = plt.subplots(1, len(pressures), figsize=(max(6.5, 5.2 * len(pressures)), 4.6), squeeze=False)
    for ax, pressure, letter in zip(axes[0], pressures, "abcdefgh"):
        seen = set()
        for pt in (q for q in points if q["pressure"] == pressure):
            style = sf.REGIME_STYLE.get(pt["regime"], sf.REGIME_STYLE["undetermined"])
            label = pt["regime"] if pt["regime"] not in seen else None
            seen.add(pt["regime"])
            ax.scatter(pt["aspect_ratio"], pt["friction"], s=70, label=label, **style)
            if math.isfinite(pt["c_mean"]):
                ax.annotate("{:.2f}".format(pt["c_mean"]), (pt["aspect_ratio"], pt["friction"]),
                            textcoords="offset points", xytext=(5, 5), fontsize=7)
        # The same axes on every panel, so a partial grid shows what is missing.
        ax.set_xlim(0, 1.05 * max(pt["aspect_ratio"] for pt in points) + 1)
        ax.set_ylim(-0.05, 1.08 * max(pt["friction"] for pt in points) + 0.05)
        ax.set_xlabel("aspect ratio AR")
        ax.set_ylabel("friction coefficient μ")
        ax.set_title("({}) p_con = {:g} kPa".format(letter, pressure / 1e3))
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("Fig 3: regime (marker), mean power-law exponent c (label)", fontsize=11)
    output = a.output or sf.default_output(a.inputs, "fig3")
    sf.save(fig, output)
    write_points(points, sf.output_stem(output) + ".csv")
    return 0


def write_points(points, path):
    columns = ["confining_pressure", "aspect_ratio", "friction", "replicas", "c_mean",
               "c_sd", "regime"]
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(columns)
        for pt in sorted(points, key=lambda q: (q["pressure"], q["aspect_ratio"], q["friction"])):
            w.writerow(["{:g}".format(pt["pressure"]), "{:g}".format(pt["aspect_ratio"]),
                        "{:g}".format(pt["friction"]), pt.get("replicas", ""),
                        "{:.3f}".format(pt["c_mean"]),
                        "{:.3f}".format(pt.get("c_sd", float("nan"))), pt["regime"]])
    print(path)


if __name__ == "__main__":
    sys.exit(main())
