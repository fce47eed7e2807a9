#!/usr/bin/env python3
"""Compare triaxial curves of single runs: (σ_y − p)/p against ε on log-log axes, with its
local slope d ln y / d ln ε, and the solid fraction, one line per input.

usage: tools/plot_curves.py CURVE.csv[=LABEL] ... -o PREFIX [--title TEXT]

Each input is a compact curve of docs/reproduction/<study>/curves/ (columns strain,
normalized_stress, solid_fraction, as tools/reproduction.py exports them), so a figure is
regenerated from committed data alone. The label defaults to the file's stem. The local
slope is taken between bins 0.05 of strain apart, over ε > 0.05. Writes PREFIX.png and
PREFIX.svg.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SLOPE_SPAN = 0.05  # strain between the two points of a local slope


def read_curve(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or not {"strain", "normalized_stress", "solid_fraction"} <= set(rows[0]):
        sys.exit(f"{path}: not a curve file (columns strain, normalized_stress, solid_fraction)")
    col = {k: np.array([float(r[k]) for r in rows]) for k in ("strain", "normalized_stress", "solid_fraction")}
    return col["strain"], col["normalized_stress"], col["solid_fraction"]


def local_slope(strain, y):
    """d ln y / d ln ε between points SLOPE_SPAN apart, at their mean strain."""
    keep = (strain > 0.05) & (y > 0)
    e, y = strain[keep], y[keep]
    mids, slopes = [], []
    for i, e0 in enumerate(e):
        j = np.searchsorted(e, e0 + SLOPE_SPAN - 1e-9)
        if j >= len(e):
            break
        mids.append(0.5 * (e0 + e[j]))
        slopes.append(np.log(y[j] / y[i]) / np.log(e[j] / e0))
    return np.array(mids), np.array(slopes)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("curves", nargs="+", help="CURVE.csv or CURVE.csv=LABEL")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--title", default="")
    a = p.parse_args()
    fig, (ax_y, ax_s, ax_phi) = plt.subplots(1, 3, figsize=(14, 4.2))
    for item in a.curves:
        path, _, label = item.partition("=")
        strain, y, phi = read_curve(path)
        label = label or os.path.splitext(os.path.basename(path))[0]
        keep = (strain > 0) & (y > 0)
        (line,) = ax_y.loglog(strain[keep], y[keep], label=label)
        mids, slopes = local_slope(strain, y)
        ax_s.plot(mids, slopes, color=line.get_color())
        ax_phi.plot(strain, phi, color=line.get_color())
    ax_y.set_xlabel("ε_y")
    ax_y.set_ylabel("(σ_y − p)/p")
    ax_y.legend(fontsize=8)
    ax_s.axhline(1.0, color="0.6", lw=0.8, ls="--")
    ax_s.set_xlabel("ε_y")
    ax_s.set_ylabel(f"local slope d ln y / d ln ε (over {SLOPE_SPAN:g} of strain)")
    ax_phi.set_xlabel("ε_y")
    ax_phi.set_ylabel("solid fraction φ")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{a.output}.{ext}", dpi=120)


if __name__ == "__main__":
    main()
