"""A tiny sweep through the real binary, then every figure script on its folder: the
tables are readable with the csv module, /analysis reads through h5py as documented, and
each of Fig 1-4 is written as PNG and SVG; then the committable export of the sweep
(tools/reproduction.py export), its Markdown table, Figure 3 pooled from exported studies
and a curve comparison drawn from the export.

usage (ctest does this): test_sweep_figures.py FIBERDEM_BINARY SOURCE_DIR
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(sys.argv[2], "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import h5py  # noqa: E402

# 20 one-element fibers compressed fast to strain 0.1 (~1 s per case): the tools are under
# test, not the physics.
BASE = """name: tiny
experiment: triaxial
fibers: {diameter: 2.4e-3, aspect_ratio: 2, elements_per_fiber: auto, count: 20}
triaxial: {confining_pressure: 1.0e4, initial_solid_fraction: 0.1, compression_strain_rate: 4.0,
           final_strain: 0.1, preparation_damping: 20.0}
output: {sample_strain: 0.005, snapshot_strain: 0, bond_force_strains: [0.1], thermo_interval: 100000}
"""
SWEEP = """base: base.yaml
name: figs
replicas: 1
vary:
  fibers.aspect_ratio: [2, 3]
  contact.friction: [0.05, 1.4]
"""


def main():
    binary, source = sys.argv[1], sys.argv[2]
    check = Checks()

    with tempfile.TemporaryDirectory() as tmp:
        for name, text in (("base.yaml", BASE), ("sweep.yaml", SWEEP)):
            with open(os.path.join(tmp, name), "w") as f:
                f.write(text)
        out = os.path.join(tmp, "out")
        proc = subprocess.run([binary, "sweep", os.path.join(tmp, "sweep.yaml"), "--out", out,
                               "--jobs", "2", "--threads", "1", "--quiet"],
                              capture_output=True, text=True)
        check(proc.returncode == 0, "sweep exit {}: {}".format(proc.returncode, proc.stderr[-2000:]))
        with open(os.path.join(out, "summary.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        check(len(rows) == 4, "4 summary rows, got {}".format(len(rows)))
        check(all(r["status"] == "completed" for r in rows), "all completed")
        check(all(r["regime"] in ("yielding", "transitional", "hardening", "undetermined")
                  for r in rows), "regime names")
        with open(os.path.join(out, "phase_diagram.csv"), newline="") as f:
            points = list(csv.DictReader(f))
        check(len(points) == 4, "4 phase-diagram points")
        with h5py.File(os.path.join(out, rows[0]["file"]), "r") as f:
            a = f["analysis"]
            check(a["regime"].asstr()[()] == rows[0]["regime"], "regime in the file and the table")
            check(a["fit_strain_range"].shape == (2,), "fit_strain_range")
            edges, density = a["bond_force_pdf/bins"][:], a["bond_force_pdf/density"][:]
            check(edges.size == density.size + 1, "pdf bins are edges")
        for k in (1, 2, 3, 4):
            script = os.path.join(source, "tools", "plot_fig{}.py".format(k))
            prefix = os.path.join(tmp, "fig{}".format(k))
            plot = subprocess.run([sys.executable, script, out, "-o", prefix],
                                  capture_output=True, text=True)
            check(plot.returncode == 0, "plot_fig{} exit {}: {}".format(k, plot.returncode, plot.stderr[-1500:]))
            for ext in (".png", ".svg"):
                path = prefix + ext
                check(os.path.exists(path) and os.path.getsize(path) > 5000,
                      "plot_fig{} wrote {}".format(k, ext))
        # The committable export, its table and the curve comparison made from it.
        study = os.path.join(tmp, "study")
        tool = os.path.join(source, "tools", "reproduction.py")
        exp = subprocess.run([sys.executable, tool, "export", out, study, "--fiberdem", binary],
                             capture_output=True, text=True)
        check(exp.returncode == 0, "reproduction.py export exit {}: {}".format(exp.returncode, exp.stderr[-1500:]))
        table = subprocess.run([sys.executable, tool, "table", study + ":friction-1.4"],
                               capture_output=True, text=True)
        lines = table.stdout.splitlines()
        check(table.returncode == 0 and len(lines) == 2 + 2 and all(line.startswith("|") for line in lines),
              "reproduction.py table: a header, a rule and the 2 cases of friction 1.4: {}".format(
                  table.stdout + table.stderr[-1500:]))
        with open(os.path.join(study, "windows.csv"), newline="") as f:
            windows = {w["case"]: w for w in csv.DictReader(f)}
        check(all(float(windows[r["case"]]["aspect_ratio"]) == float(r["fibers.aspect_ratio"])
                  and float(windows[r["case"]]["friction"]) == float(r["contact.friction"])
                  and float(windows[r["case"]]["confining_pressure"]) == 1.0e4 for r in rows),
              "windows.csv holds each case's parameters, the study's fixed ones too")
        # Figure 3 from exported studies: a case found in two studies (a shared case) is two
        # replicas of one point, so two copies of the study give 4 points of 2 replicas.
        twin = os.path.join(tmp, "study_twin")
        shutil.copytree(study, twin)
        prefix = os.path.join(tmp, "fig3_studies")
        plot = subprocess.run([sys.executable, os.path.join(source, "tools", "plot_fig3.py"),
                               study, twin, "-o", prefix], capture_output=True, text=True)
        check(plot.returncode == 0, "plot_fig3 on studies exit {}: {}".format(
            plot.returncode, plot.stderr[-1500:]))
        with open(prefix + ".csv", newline="") as f:
            pooled = list(csv.DictReader(f))
        c_of = {(float(r["fibers.aspect_ratio"]), float(r["contact.friction"])):
                float(r["power_law_c"]) for r in rows}
        # c is undefined (nan) where the run ends before the fit window: nan then.
        same = lambda a, b: abs(a - b) < 1e-3 or (math.isnan(a) and math.isnan(b))  # noqa: E731
        check(len(pooled) == 4 and all(p["replicas"] == "2" for p in pooled)
              and all(same(float(p["c_mean"]), c_of[(float(p["aspect_ratio"]), float(p["friction"]))])
                      for p in pooled),
              "plot_fig3 pools the studies' replicas: {}".format(pooled))
        curves = sorted(os.listdir(os.path.join(study, "curves")))
        check(len(curves) == 4, "4 exported curves, got {}".format(curves))
        prefix = os.path.join(tmp, "compare")
        plot = subprocess.run([sys.executable, os.path.join(source, "tools", "plot_curves.py")]
                              + [os.path.join(study, "curves", c) + "=" + c for c in curves[:2]]
                              + ["-o", prefix], capture_output=True, text=True)
        check(plot.returncode == 0 and os.path.getsize(prefix + ".png") > 5000
              and os.path.getsize(prefix + ".svg") > 5000,
              "plot_curves exit {}: {}".format(plot.returncode, plot.stderr[-1500:]))
    return check.exit_status("sweep figures OK")


if __name__ == "__main__":
    sys.exit(main())
