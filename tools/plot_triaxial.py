#!/usr/bin/env python3
"""Figure-1-style plots from one or more fiberdem triaxial result files.

Panels: (a) normalised deviatoric stress (sigma_y - p)/p against axial strain,
(b) solid fraction against axial strain, (c) PDF of the normalised axial bond force
f_b/(E_b A) at the last stored strain, on a log scale (the paper's Figure 4 style).
Curves are labelled by aspect ratio and friction read from each file's /config.

usage: tools/plot_triaxial.py RESULT.h5 [RESULT.h5 ...] [-o FIGURE.png]
       tools/plot_triaxial.py --watch RESULT.h5 [--interval S] [--max-updates N] [-o FIGURE.png]

A file that is still being written is read as of its last flushed sample (tools/live_result.py).
--watch redraws the figure every --interval seconds (rewriting FIGURE.png) until every run's
file says it finished, or after --max-updates figures.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()

import live_result  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def config_value(config_text, section, key):
    """A scalar from the stored YAML config, without a YAML library (flat sections)."""
    current = None
    for line in config_text.splitlines():
        if line and not line.startswith(" ") and line.rstrip().endswith(":"):
            current = line.strip()[:-1]
            continue
        stripped = line.strip()
        if current == section and stripped.startswith(key + ":"):
            return stripped.split(":", 1)[1].strip()
    return None


def label_for(f, by_file=False):
    if by_file:
        return os.path.splitext(os.path.basename(f.filename))[0]
    cfg = f.attrs["config"]
    ar = config_value(cfg, "fibers", "aspect_ratio")
    mu = config_value(cfg, "contact", "friction")
    return "AR {}, μ {}".format(ar, mu) if ar else os.path.basename(f.filename)


def pdf(values, bins=40):
    values = np.asarray(values)
    if values.size == 0:
        return np.array([]), np.array([])
    hist, edges = np.histogram(values, bins=bins, density=True)
    centres = 0.5 * (edges[1:] + edges[:-1])
    keep = hist > 0
    return centres[keep], hist[keep]


def load(path, by_file=False):
    """What the figure shows of one result file, read from a consistent state of it (also
    while the run writes it); None when it is not a triaxial result."""
    def reader(f):
        cfg = f.attrs["config"]
        if "experiment: triaxial" not in cfg:
            return None
        d = {"label": label_for(f, by_file), "finished": live_result.finished(f),
             "p": float(config_value(cfg, "triaxial", "confining_pressure")),
             "strain": np.array([]), "stress_axial": np.array([]), "solid_fraction": np.array([]),
             "bonds": None}
        if "timeseries/strain" in f:
            ts = f["timeseries"]
            d["strain"] = ts["strain"][:]
            d["stress_axial"] = ts["stress_axial"][:]
            d["solid_fraction"] = ts["solid_fraction"][:]
        if "bond_forces" in f and len(f["bond_forces"]):
            last = sorted(f["bond_forces"].keys(), key=int)[-1]
            if "axial_normalized" in f["bond_forces"][last]:
                d["bonds"] = (f["bond_forces"][last]["axial_normalized"][:],
                              f["bond_forces"][last].attrs["strain"])
        return d
    return live_result.read(path, reader)


def draw(files, out, by_file=False):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for path in files:
        d = load(path, by_file)
        if d is None:
            sys.stderr.write("plot_triaxial: {} is not a triaxial result\n".format(path))
            plt.close(fig)
            return 2
        label = d["label"] if d["finished"] else d["label"] + " (running)"
        p = d["p"]
        axes[0].plot(d["strain"], (d["stress_axial"] - p) / p, label=label)
        axes[1].plot(d["strain"], d["solid_fraction"], label=label)
        if d["bonds"] is not None:
            x, y = pdf(d["bonds"][0])
            axes[2].semilogy(x, y, "o-", ms=3, label="{} (ε = {:.2f})".format(label, d["bonds"][1]))
    axes[0].set_xlabel("axial strain ε_y")
    axes[0].set_ylabel("(σ_y − p) / p")
    axes[1].set_xlabel("axial strain ε_y")
    axes[1].set_ylabel("solid fraction")
    axes[2].set_xlabel("f_b / (E_b A)")
    axes[2].set_ylabel("PDF")
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout()
    # Written under a temporary name and renamed: a viewer never sees half an image.
    for target in [out] + ([out[:-4] + ".svg"] if out.endswith(".png") else []):
        root, ext = os.path.splitext(target)
        tmp = root + ".partial" + ext
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, target)
    plt.close(fig)
    return 0


def watch(files, out, by_file, interval, max_updates):
    """Redraws until every file's run has finished (one last figure of the final state) or
    max_updates figures are drawn (0 = no limit). Prints one line per figure."""
    updates = 0
    while True:
        done = all(live_result.read(f, live_result.finished) for f in files)
        code = draw(files, out, by_file)
        if code != 0:
            return code
        updates += 1
        print("{} update {}{}".format(out, updates, " (finished)" if done else ""), flush=True)
        if done or (max_updates and updates >= max_updates):
            return 0
        time.sleep(interval)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", nargs="+")
    p.add_argument("-o", "--output", default=None, help="figure (default: first result with .png)")
    p.add_argument("--label-by-file", action="store_true",
                   help="label curves by file name (runs that differ in rate or seed only)")
    p.add_argument("--watch", action="store_true",
                   help="redraw as the runs go, until their files say they finished")
    p.add_argument("--interval", type=float, default=10.0, help="--watch: seconds between figures")
    p.add_argument("--max-updates", type=int, default=0,
                   help="--watch: stop after this many figures (default: when finished)")
    a = p.parse_args()
    out = a.output or os.path.splitext(a.results[0])[0] + ".png"
    if a.watch:
        return watch(a.results, out, a.label_by_file, a.interval, a.max_updates)
    code = draw(a.results, out, a.label_by_file)
    if code == 0:
        print(out)
    return code


if __name__ == "__main__":
    sys.exit(main())
