#!/usr/bin/env python3
"""Draws a figure from one fiberdem result file.

scene results: kinetic and bond energy against time and, when positions were sampled,
the trajectory of the last element of every fiber (the displacement from its start).
triaxial results: the Figure-1-style panels of tools/plot_triaxial.py.

usage: tools/plot_result.py RESULT.h5 [-o FIGURE.png]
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


def plot_scene(f, out):
    ts = f["timeseries"]
    t = ts["time"][:]
    panels = 2 if "positions" in ts else 1
    fig, axes = plt.subplots(1, panels, figsize=(5.5 * panels, 4), squeeze=False)
    ax = axes[0][0]
    ax.plot(t, ts["kinetic_energy"][:], label="kinetic")
    if "bond_energy" in ts:
        ax.plot(t, ts["bond_energy"][:], label="bond (elastic)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("energy (J)")
    ax.legend()
    if panels == 2:
        x = ts["positions"][:]  # samples x N x 3
        first = f["fibers/first_element"][:]
        ax = axes[0][1]
        for k in range(len(first) - 1):
            tip = first[k + 1] - 1
            d = x[:, tip, :] - x[0, tip, :]
            ax.plot(t, np.linalg.norm(d, axis=1) * 1e3, label="fiber {} tip".format(k))
        ax.set_xlabel("time (s)")
        ax.set_ylabel("tip displacement (mm)")
        if len(first) <= 9:
            ax.legend()
    fig.suptitle(os.path.basename(f.filename))
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("result")
    p.add_argument("-o", "--output", help="figure file (default: RESULT with .png)")
    a = p.parse_args()
    out = a.output or os.path.splitext(a.result)[0] + ".png"
    try:
        f = h5py.File(a.result, "r")
    except OSError as e:
        sys.stderr.write("plot_result: cannot open {}: {}\n".format(a.result, e))
        return 2
    with f:
        if "timeseries/stress_axial" in f:
            import plot_triaxial
            f.close()
            code = plot_triaxial.draw([a.result], out)
            if code == 0:
                print(out)
            return code
        if "timeseries" not in f:
            sys.stderr.write("plot_result: {} has no /timeseries\n".format(a.result))
            return 2
        plot_scene(f, out)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
