#!/usr/bin/env python3
"""The paper's Figure 2 from a sweep: normalised deviatoric stress and solid fraction
against axial strain, one replica-averaged curve per friction coefficient, at the aspect
ratio and pressure given (nearest present; defaults: the paper's AR 25, 1 kPa).

usage: tools/plot_fig2.py SWEEP_DIR|RESULT.h5 ... [--aspect-ratio 25] [--pressure 1e3] [-o PREFIX]
writes PREFIX.png and PREFIX.svg (default: SWEEP_DIR/fig2)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_sweep_curves  # noqa: E402

if __name__ == "__main__":
    sys.exit(plot_sweep_curves.main(
        __doc__, "plot_fig2", "friction",
        [("--aspect-ratio", "aspect_ratio", 25.0), ("--pressure", "pressure", 1.0e3)],
        "Fig 2: by friction"))
