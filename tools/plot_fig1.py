#!/usr/bin/env python3
"""The paper's Figure 1d/1e from a sweep: normalised deviatoric stress (σ_y − p)/p and
solid fraction against axial strain, one replica-averaged curve per aspect ratio, at the
friction and confining pressure given (nearest present; defaults: the paper's μ = 1.4,
10 kPa).

usage: tools/plot_fig1.py SWEEP_DIR|RESULT.h5 ... [--friction 1.4] [--pressure 1e4] [-o PREFIX]
writes PREFIX.png and PREFIX.svg (default: SWEEP_DIR/fig1)
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_sweep_curves  # noqa: E402
import sweep_figures as sf  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+")
    p.add_argument("--friction", type=float, default=1.4)
    p.add_argument("--pressure", type=float, default=1.0e4)
    p.add_argument("-o", "--output")
    a = p.parse_args()
    cases = sf.load_cases(a.inputs)
    if not cases:
        sys.stderr.write("plot_fig1: no triaxial results in {}\n".format(" ".join(a.inputs)))
        return 2
    plot_sweep_curves.draw(cases, "aspect_ratio", {"friction": a.friction, "pressure": a.pressure},
                           a.output or sf.default_output(a.inputs, "fig1"), "Fig 1d/1e: by aspect ratio")
    return 0


if __name__ == "__main__":
    sys.exit(main())
