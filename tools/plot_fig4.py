#!/usr/bin/env python3
"""The paper's Figure 4 from a sweep: (a) PDFs of the normalised bond axial force
f_b/(E_b A) by aspect ratio at fixed friction, (b) by friction at fixed aspect ratio (the
last stored bond-force sample, pooled over replicas, log scale as in the paper), (c) β_b
against aspect ratio, one line per friction, and (d) against friction, one line per aspect
ratio (replica mean ± standard deviation of /analysis/beta_b).

usage: tools/plot_fig4.py SWEEP_DIR|RESULT.h5 ... [--friction 1.4] [--aspect-ratio 13]
                          [--pressure 1e3] [-o PREFIX]
writes PREFIX.png and PREFIX.svg (default: SWEEP_DIR/fig4)
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_figures as sf  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def by(cases, attr):
    groups = {}
    for c in cases:
        groups.setdefault(getattr(c, attr), []).append(c)
    return groups


def beta_line(ax, groups, x_attr, label_fmt):
    for key in sorted(groups):
        per_x = by(groups[key], x_attr)
        xs, ms, ss = [], [], []
        for x in sorted(per_x):
            b = [c.beta_b for c in per_x[x] if math.isfinite(c.beta_b)]
            if b:
                xs.append(x)
                ms.append(np.mean(b))
                ss.append(np.std(b, ddof=1) if len(b) > 1 else 0.0)
        if xs:
            ax.errorbar(xs, ms, yerr=ss, marker="o", capsize=3, label=label_fmt.format(key))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+")
    p.add_argument("--friction", type=float, default=1.4)
    p.add_argument("--aspect-ratio", type=float, default=13.0)
    p.add_argument("--pressure", type=float, default=1.0e3)
    p.add_argument("-o", "--output")
    a = p.parse_args()
    cases = sf.load_cases(a.inputs)
    if not cases:
        sys.stderr.write("plot_fig4: no triaxial results in {}\n".format(" ".join(a.inputs)))
        return 2
    pressure = sf.nearest([c.pressure for c in cases], a.pressure)
    cases = [c for c in cases if c.pressure == pressure]
    mu = sf.nearest([c.friction for c in cases], a.friction)
    ar = sf.nearest([c.aspect_ratio for c in cases], a.aspect_ratio)

    fig, axes = plt.subplots(1, 4, figsize=(19, 4.3))
    for key, reps in sorted(by([c for c in cases if c.friction == mu], "aspect_ratio").items()):
        x, y = sf.pooled_pdf(reps)
        if len(x):
            axes[0].semilogy(x, y, "o-", ms=3, label="AR = {:g}".format(key))
    axes[0].set_title("(a) μ = {:g}".format(mu))
    for key, reps in sorted(by([c for c in cases if c.aspect_ratio == ar], "friction").items()):
        x, y = sf.pooled_pdf(reps)
        if len(x):
            axes[1].semilogy(x, y, "o-", ms=3, label="μ = {:g}".format(key))
    axes[1].set_title("(b) AR = {:g}".format(ar))
    for ax in axes[:2]:
        ax.set_xlabel("f_b / (E_b A)")
        ax.set_ylabel("PDF P")
    beta_line(axes[2], by(cases, "friction"), "aspect_ratio", "μ = {:g}")
    axes[2].set_xlabel("aspect ratio AR")
    axes[2].set_title("(c) β_b against AR")
    beta_line(axes[3], by(cases, "aspect_ratio"), "friction", "AR = {:g}")
    axes[3].set_xlabel("friction coefficient μ")
    axes[3].set_title("(d) β_b against μ")
    for ax in axes[2:]:
        ax.set_ylabel("β_b")
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.suptitle("Fig 4: bond-force PDFs and β_b (p_con = {:g} kPa)".format(pressure / 1e3))
    sf.save(fig, a.output or sf.default_output(a.inputs, "fig4"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
