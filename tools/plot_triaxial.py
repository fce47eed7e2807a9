#!/usr/bin/env python3
"""Figure-1-style plots from one or more fiberdem triaxial result files.

Panels: (a) normalised deviatoric stress (sigma_y - p)/p against axial strain,
(b) solid fraction against axial strain, (c) PDF of the normalised axial bond force
f_b/(E_b A) at the last stored strain, on a log scale (the paper's Figure 4 style).
Curves are labelled by aspect ratio and friction read from each file's /config.

usage: tools/plot_triaxial.py RESULT.h5 [RESULT.h5 ...] [-o FIGURE.png]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()

import h5py  # noqa: E402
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


def draw(files, out, by_file=False):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for path in files:
        with h5py.File(path, "r") as f:
            if "timeseries/stress_axial" not in f:
                sys.stderr.write("plot_triaxial: {} is not a triaxial result\n".format(path))
                return 2
            ts = f["timeseries"]
            p = float(config_value(f.attrs["config"], "triaxial", "confining_pressure"))
            strain = ts["strain"][:]
            label = label_for(f, by_file)
            axes[0].plot(strain, (ts["stress_axial"][:] - p) / p, label=label)
            axes[1].plot(strain, ts["solid_fraction"][:], label=label)
            if "bond_forces" in f and len(f["bond_forces"]):
                last = sorted(f["bond_forces"].keys(), key=int)[-1]
                x, y = pdf(f["bond_forces"][last]["axial_normalized"][:])
                eps = f["bond_forces"][last].attrs["strain"]
                axes[2].semilogy(x, y, "o-", ms=3, label="{} (ε = {:.2f})".format(label, eps))
    axes[0].set_xlabel("axial strain ε_y")
    axes[0].set_ylabel("(σ_y − p) / p")
    axes[1].set_xlabel("axial strain ε_y")
    axes[1].set_ylabel("solid fraction")
    axes[2].set_xlabel("f_b / (E_b A)")
    axes[2].set_ylabel("PDF")
    for ax in axes:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    if out.endswith(".png"):
        fig.savefig(out[:-4] + ".svg")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", nargs="+")
    p.add_argument("-o", "--output", default=None, help="figure (default: first result with .png)")
    p.add_argument("--label-by-file", action="store_true",
                   help="label curves by file name (runs that differ in rate or seed only)")
    a = p.parse_args()
    out = a.output or os.path.splitext(a.results[0])[0] + ".png"
    code = draw(a.results, out, a.label_by_file)
    if code == 0:
        print(out)
    return code


if __name__ == "__main__":
    sys.exit(main())
