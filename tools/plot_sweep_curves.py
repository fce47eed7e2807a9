"""Replica-averaged triaxial curves grouped by one parameter: the paper's Fig 1d/1e
(by aspect ratio at fixed friction and pressure) and Fig 2 (by friction at fixed aspect
ratio and pressure). Used by plot_fig1.py and plot_fig2.py."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_figures as sf  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def draw(cases, by, fixed, output, title):
    """by: 'aspect_ratio' or 'friction'; fixed: {attribute: target} picked as the nearest
    values present. Returns the number of curves drawn."""
    for attr, target in fixed.items():
        value = sf.nearest([getattr(c, attr) for c in cases], target)
        cases = [c for c in cases if getattr(c, attr) == value]
        fixed[attr] = value
    groups = {}
    for c in cases:
        groups.setdefault(getattr(c, by), []).append(c)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    symbol = {"aspect_ratio": "AR", "friction": "μ"}[by]
    for value in sorted(groups):
        reps = groups[value]
        label = "{} = {:g} ({} run{})".format(symbol, value, len(reps), "s" if len(reps) > 1 else "")
        x, y = sf.mean_curve(reps, lambda c: c.normalized_stress())
        axes[0].plot(x, y, label=label)
        x, y = sf.mean_curve(reps, lambda c: c.solid_fraction)
        axes[1].plot(x, y, label=label)
    axes[0].set_xlabel("axial strain ε_y")
    axes[0].set_ylabel("(σ_y − p_con) / p_con")
    axes[1].set_xlabel("axial strain ε_y")
    axes[1].set_ylabel("solid volume fraction")
    names = {"aspect_ratio": "AR", "friction": "μ", "pressure": "p_con"}
    fixed_text = ", ".join("{} = {:g}{}".format(names[k], v, " Pa" if k == "pressure" else "")
                           for k, v in fixed.items() if v is not None)
    fig.suptitle("{} ({})".format(title, fixed_text))
    for ax in axes:
        ax.legend(fontsize=8)
    sf.save(fig, output)
    return len(groups)


def main(doc, name, by, fixed_options, title):
    """The command line shared by plot_fig1.py and plot_fig2.py: result inputs, one option
    per fixed parameter (fixed_options: (flag, key, default) triples), -o PREFIX."""
    import argparse

    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+")
    for flag, key, default in fixed_options:
        p.add_argument(flag, dest=key, type=float, default=default)
    p.add_argument("-o", "--output")
    a = p.parse_args()
    cases = sf.load_cases(a.inputs)
    if not cases:
        sys.stderr.write("{}: no triaxial results in {}\n".format(name, " ".join(a.inputs)))
        return 2
    fixed = {key: getattr(a, key) for _, key, _ in fixed_options}
    draw(cases, by, fixed, a.output or sf.default_output(a.inputs, name.replace("plot_", "")), title)
    return 0
