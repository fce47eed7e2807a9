#!/usr/bin/env python3
"""The paper's Figure 1d/1e from a sweep: normalised deviatoric stress (σ_y − p)/p and
solid fraction against axial strain, one replica-averaged curve per aspect ratio, at the
friction and confining pressure given (nearest present; defaults: the paper's μ = 1.4,
10 kPa).

usage: tools/plot_fig1.py SWEEP_DIR|RESULT.h5 ... [--friction 1.4] [--pressure 1e4] [-o PREFIX]
writes PREFIX.png and PREFIX.svg (default: SWEEP_DIR/fig1)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_sweep_curves  # noqa: E402

if __name__ == "__main__":
    sys.exit(plot_sweep_curves.main(
        __doc__, "plot_fig1", "aspect_ratio",
        [("--friction", "friction", 1.4), ("--pressure", "pressure", 1.0e4)],
        "Fig 1d/1e: by aspect ratio"))
