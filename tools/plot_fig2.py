#!/usr/bin/env python3
"""The paper's Figure 2 from a sweep: normalised deviatoric stress and solid fraction
against axial strain, one replica-averaged curve per friction coefficient, at the aspect
ratio and pressure given (nearest present; defaults: the paper's AR 25, 1 kPa).

usage: tools/plot_fig2.py SWEEP_DIR|RESULT.h5 ... [--aspect-ratio 25] [--pressure 1e3] [-o PREFIX]
writes PREFIX.png and PREFIX.svg (default: SWEEP_DIR/fig2)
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
    p.add_argument("--aspect-ratio", type=float, default=25.0)
    p.add_argument("--pressure", type=float, default=1.0e3)
    p.add_argument("-o", "--output")
    a = p.parse_args()
    cases = sf.load_cases(a.inputs)
    if not cases:
        sys.stderr.write("plot_fig2: no triaxial results in {}\n".format(" ".join(a.inputs)))
        return 2
    plot_sweep_curves.draw(cases, "friction", {"aspect_ratio": a.aspect_ratio, "pressure": a.pressure},
                           a.output or sf.default_output(a.inputs, "fig2"), "Fig 2: by friction")
    return 0


if __name__ == "__main__":
    sys.exit(main())
