"""Shared reading and drawing for the sweep figure scripts (plot_fig1.py ... plot_fig4.py).

A sweep folder (written by `fiberdem sweep`) holds <case>.h5 result files, summary.csv
and phase_diagram.csv. The scripts also accept result files directly. Every case is read
into a Case: its parameters (aspect ratio, friction, confining pressure, seed; from
/config, which holds the values after the sweep's --set overrides), its curves and its
/analysis (written by `fiberdem analyze` or the sweep; docs/analysis.md).
Only the standard library, numpy, h5py and matplotlib are used.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401
import numpy as np  # noqa: E402

from plot_triaxial import config_value  # noqa: E402  (flat block-style sections)

try:  # PyYAML reads flow-style configs too; the flat reader above is the fallback
    import yaml
except ImportError:  # pragma: no cover
    yaml = None

# Marker and colour of each regime in Fig 3 (the paper draws circles; the regime is told
# by colour and shape here so it survives grey-scale printing).
REGIME_STYLE = {
    "yielding": dict(marker="o", color="tab:blue"),
    "transitional": dict(marker="^", color="tab:orange"),
    "hardening": dict(marker="s", color="tab:red"),
    "undetermined": dict(marker="x", color="0.5"),
    # a parameter point none of whose replicas completed (phase_diagram.csv: completed = 0)
    "no completed run": dict(marker="X", color="0.75"),
}


def read_config(text):
    """The experiment tree of a result file's /config text (the values after --set)."""
    if yaml is not None:
        try:
            tree = yaml.safe_load(text)
            if isinstance(tree, dict):
                return tree
        except yaml.YAMLError:
            pass
    tree = {}
    for section, key in (("fibers", "aspect_ratio"), ("contact", "friction"),
                         ("triaxial", "confining_pressure"), ("material", "youngs_modulus")):
        value = config_value(text, section, key)
        if value is not None:
            tree.setdefault(section, {})[key] = value
    seed = config_value(text, "", "seed")
    if seed is not None:
        tree["seed"] = seed
    return tree


def config_number(tree, section, key, default=float("nan")):
    try:
        return float(tree[section][key])
    except (KeyError, TypeError, ValueError):
        return default


def _scalar(group, name, default=float("nan")):
    if group is None or name not in group:
        return default
    value = group[name][()]
    if isinstance(value, bytes):
        return value.decode()
    return value


class Case:
    """One triaxial result: parameters, curves, analysis and the last bond-force sample."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.splitext(os.path.basename(path))[0]
        with h5py.File(path, "r") as f:
            tree = read_config(f.attrs["config"])
            self.aspect_ratio = config_number(tree, "fibers", "aspect_ratio")
            self.friction = config_number(tree, "contact", "friction")
            self.pressure = config_number(tree, "triaxial", "confining_pressure")
            self.seed = tree.get("seed", "")
            self.triaxial = "timeseries/stress_axial" in f
            ts = f["timeseries"] if "timeseries" in f else {}
            self.strain = ts["strain"][:] if self.triaxial else np.array([])
            self.stress = ts["stress_axial"][:] if self.triaxial else np.array([])
            self.solid_fraction = ts["solid_fraction"][:] if self.triaxial else np.array([])
            a = f["analysis"] if "analysis" in f else None
            self.analyzed = a is not None
            self.c = float(_scalar(a, "power_law_c"))
            self.c_stderr = float(_scalar(a, "c_stderr"))
            self.regime = _scalar(a, "regime", "undetermined")
            self.beta_b = float(_scalar(a, "beta_b"))
            self.beta_b_stderr = float(_scalar(a, "beta_b_stderr"))
            self.bond_forces = np.array([])
            self.bond_strain = float("nan")
            if "bond_forces" in f and len(f["bond_forces"]):
                last = sorted(f["bond_forces"].keys(), key=int)[-1]
                self.bond_forces = f["bond_forces"][last]["axial_normalized"][:]
                self.bond_strain = float(f["bond_forces"][last].attrs["strain"])

    def normalized_stress(self):
        return (self.stress - self.pressure) / self.pressure


def result_paths(inputs):
    """The .h5 files of the given folders (top level only: .partial is skipped) and files."""
    paths = []
    for item in inputs:
        if os.path.isdir(item):
            paths += sorted(os.path.join(item, n) for n in os.listdir(item) if n.endswith(".h5"))
        elif item.endswith(".h5"):
            paths.append(item)
    return paths


def load_cases(inputs):
    cases = []
    for path in result_paths(inputs):
        try:
            case = Case(path)
        except (OSError, KeyError) as e:
            sys.stderr.write("skipping {}: {}\n".format(path, e))
            continue
        if case.triaxial:
            cases.append(case)
    return cases


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def nearest(values, target):
    """The member of `values` closest to target (exact matches of floats from YAML text)."""
    values = sorted(set(values))
    return min(values, key=lambda v: abs(v - target)) if values else None


def mean_curve(cases, series):
    """Replica average of a curve on the strain grid of the shortest replica (the paper's
    Fig 1-2 curves are averages of three tests)."""
    grid = min((c.strain for c in cases), key=lambda s: s[-1] if len(s) else 0.0)
    if len(grid) == 0:
        return grid, grid
    ys = [np.interp(grid, c.strain, series(c)) for c in cases]
    return grid, np.mean(ys, axis=0)


def pooled_pdf(cases, bins=40):
    """PDF of f_b/(E_b A) over the pooled last bond-force samples of the replicas."""
    values = np.concatenate([c.bond_forces for c in cases]) if cases else np.array([])
    if values.size == 0:
        return np.array([]), np.array([])
    density, edges = np.histogram(values, bins=bins, density=True)
    centres = 0.5 * (edges[1:] + edges[:-1])
    keep = density > 0
    return centres[keep], density[keep]


def output_stem(output):
    """OUTPUT without a .png or .svg extension: the prefix of a figure's files."""
    return os.path.splitext(output)[0] if output.endswith((".png", ".svg")) else output


def save(fig, output):
    """Writes OUTPUT.png and OUTPUT.svg (output given with or without an extension)."""
    stem = output_stem(output)
    os.makedirs(os.path.dirname(os.path.abspath(stem)), exist_ok=True)
    fig.tight_layout()
    fig.savefig(stem + ".png", dpi=130)
    fig.savefig(stem + ".svg")
    print(stem + ".png")
    print(stem + ".svg")


def default_output(inputs, name):
    first = inputs[0]
    folder = first if os.path.isdir(first) else os.path.dirname(os.path.abspath(first))
    return os.path.join(folder, name)
