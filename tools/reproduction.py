#!/usr/bin/env python3
"""Compact, committable results of a sweep for docs/reproduction/<study>/.

usage: tools/reproduction.py export SWEEP_DIR STUDY_DIR [--fiberdem BIN]
       tools/reproduction.py table STUDY_DIR[:CASE_SUBSTRING] ...

Writes into STUDY_DIR:
- summary.csv and phase_diagram.csv, as `fiberdem sweep` wrote them;
- curves/<case>.csv for every completed case: strain, (sigma_y - p)/p, solid fraction and
  coordination averaged over bins 0.005 of strain wide, centred on multiples of 0.005;
- windows.csv: one row per completed case with its parameters (aspect ratio, friction,
  confining pressure, Young's modulus, seed: from the file's /config, so a study's fixed
  values are there too), the power-law exponent c over several
  strain windows (fitted by `fiberdem analyze`, the one implementation of the fit), the
  onset of hardening (below), beta_b at every bond-force sample, the prepared state and the
  run's cost.

The onset of hardening is the first strain e = 0.15, 0.16, ... at which the local exponent,
c fitted over [e - 0.05, e + 0.05], reaches 1 (the paper's "stress increases rapidly with
increasing strain at large strains"), and the solid fraction there; empty when the local
exponent stays below 1 to the end. It does not depend on a fit window over the whole curve:
a packing whose onset comes well before the final strain has c > 1 over [0.1, end].

The result files are read, never written: each is analysed as a temporary copy.

`table` prints one Markdown row per exported case (of the study folders given, optionally
only the cases whose name contains CASE_SUBSTRING), from their summary.csv and windows.csv:
c by the analysis default (fit from 0.1 to the final strain) and over [0.1, 0.5] and
[0.05, 0.3], the final (sigma_y - p)/p, the prepared solid fraction and its change, the
prepared coordination, beta_b at the last bond-force sample, and the cost in element-steps
(millions) with the wall time. The sensitivity table of docs/reproduction.md is made so.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import h5py  # noqa: E402
import numpy as np  # noqa: E402
import sweep_figures as sf  # noqa: E402

BIN = 0.005
# (label, fit window): the analysis default [0.1, end], the earlier default [0.05, 0.3],
# the whole curve past the rise, and local slopes over 0.1-wide windows.
WINDOWS = [("c_0.1_0.5", 0.1, 0.5), ("c_0.05_0.3", 0.05, 0.3), ("c_0.05_0.5", 0.05, 0.5),
           ("slope_0.1_0.2", 0.1, 0.2), ("slope_0.2_0.3", 0.2, 0.3),
           ("slope_0.3_0.4", 0.3, 0.4), ("slope_0.4_0.5", 0.4, 0.5)]
# The scan for the onset of hardening: window centres from ONSET_FIRST in steps of
# ONSET_STEP, each window ONSET_HALF_WIDTH either side (the first is [0.1, 0.2], past the
# initial rise, as the analysis default's fit).
ONSET_FIRST, ONSET_STEP, ONSET_HALF_WIDTH = 0.15, 0.01, 0.05
# Columns of windows.csv that place a case in the paper's figures, whatever the study varied.
PARAMETERS = [("aspect_ratio", "fibers", "aspect_ratio"), ("friction", "contact", "friction"),
              ("confining_pressure", "triaxial", "confining_pressure"),
              ("youngs_modulus", "material", "youngs_modulus")]


def default_binary():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.join(os.path.dirname(here), "build", "fiberdem")


def compact_curve(f):
    ts = f["timeseries"]
    strain = ts["strain"][:]
    p = float(f["analysis/confining_pressure"][()])
    y = (ts["stress_axial"][:] - p) / p
    phi = ts["solid_fraction"][:]
    z = ts["coordination"][:]
    rows = []
    k = 0
    while k * BIN <= strain.max() + 0.5 * BIN:
        sel = np.abs(strain - k * BIN) < 0.5 * BIN
        if sel.any():
            rows.append((k * BIN, y[sel].mean(), phi[sel].mean(), z[sel].mean()))
        k += 1
    return rows


def fitted_c(binary, path, lo, hi):
    """c of `fiberdem analyze` over [lo, hi] on a scratch copy; NaN when the fit is invalid."""
    with tempfile.TemporaryDirectory() as tmp:
        csv_path = os.path.join(tmp, "a.csv")
        r = subprocess.run([binary, "analyze", path, "--fit-min-strain", str(lo),
                            "--fit-max-strain", str(hi), "--csv", csv_path],
                           capture_output=True, text=True)
        if r.returncode not in (0, 1) or not os.path.exists(csv_path):
            raise RuntimeError("fiberdem analyze failed on {}: {}".format(path, r.stderr))
        with open(csv_path) as fh:
            row = next(csv.DictReader(fh))
        return float(row["power_law_c"]) if row["power_law_c"] not in ("", "nan") else float("nan")


def hardening_onset(local_c, final_strain):
    """The first window centre e = ONSET_FIRST + k ONSET_STEP, with e + ONSET_HALF_WIDTH not
    past final_strain, at which local_c(e - ONSET_HALF_WIDTH, e + ONSET_HALF_WIDTH) >= 1;
    None when there is none. A NaN exponent (an invalid fit) does not count."""
    k = 0
    while True:
        e = round(ONSET_FIRST + k * ONSET_STEP, 6)
        if e + ONSET_HALF_WIDTH > final_strain + 1e-9:
            return None
        if local_c(e - ONSET_HALF_WIDTH, e + ONSET_HALF_WIDTH) >= 1.0:
            return e
        k += 1


def parameters(f):
    """The physical parameters of a result (its /config after --set) that locate it in the
    paper's figures: a study's fixed values are not columns of its summary.csv."""
    tree = sf.read_config(f.attrs["config"])
    row = {column: "{:g}".format(sf.config_number(tree, section, key))
           for column, section, key in PARAMETERS}
    row["seed"] = str(tree.get("seed", ""))
    return row


def export(sweep_dir, study_dir, binary):
    os.makedirs(os.path.join(study_dir, "curves"), exist_ok=True)
    for name in ("summary.csv", "phase_diagram.csv"):
        shutil.copyfile(os.path.join(sweep_dir, name), os.path.join(study_dir, name))
    with open(os.path.join(sweep_dir, "summary.csv")) as fh:
        cases = [r for r in csv.DictReader(fh) if r["status"] == "completed"]
    rows = []
    for case in cases:
        src = os.path.join(sweep_dir, case["file"])
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, case["file"])
            shutil.copyfile(src, path)
            cs = {label: fitted_c(binary, path, lo, hi) for label, lo, hi in WINDOWS}
            with h5py.File(path, "r") as f:
                final_strain = float(f["timeseries/strain"][-1])
            onset = hardening_onset(lambda lo, hi: fitted_c(binary, path, lo, hi), final_strain)
            # Last: the default window, so the copy's /analysis is the default one.
            subprocess.run([binary, "analyze", path], capture_output=True, check=False)
            with h5py.File(path, "r") as f:
                curve = compact_curve(f)
                prov = f["provenance"].attrs
                a = f["analysis"]
                ts = f["timeseries"]
                betas = a["beta_b_by_sample"][:]
                beta_strains = a["bond_force_sample_strains"][:]
                row = {"case": case["case"]}
                row.update(parameters(f))
                row.update({k: "{:.4f}".format(v) for k, v in cs.items()})
                at_onset = [r for r in curve if onset is not None and abs(r[0] - onset) < 0.5 * BIN]
                row.update({
                    "hardening_onset_strain": "" if onset is None else "{:.2f}".format(onset),
                    "hardening_onset_solid_fraction":
                        "{:.4f}".format(at_onset[0][2]) if at_onset else "",
                })
                row.update({
                    "final_normalized_stress": "{:.4f}".format(
                        float(a["final_normalized_stress"][()])),
                    "prepared_solid_fraction": "{:.4f}".format(ts["solid_fraction"][0]),
                    "solid_fraction_change": "{:.4f}".format(
                        ts["solid_fraction"][-1] - ts["solid_fraction"][0]),
                    "prepared_coordination": "{:.3f}".format(ts["coordination"][0]),
                    "final_coordination": "{:.3f}".format(ts["coordination"][-1]),
                    "beta_b_by_strain": " ".join("{:.2f}:{:.4g}".format(s, b)
                                                 for s, b in zip(beta_strains, betas)),
                    "preparation_time": "{:.4f}".format(prov["preparation_time"]),
                    "time_step": "{:.4g}".format(prov["time_step"]),
                    "steps": str(int(prov["steps"])),
                    "elements": str(int(prov["elements"])),
                    "threads": str(int(prov["threads"])),
                    "wall_seconds": "{:.0f}".format(prov["wall_seconds"]),
                    # Absent in files written before fiberdem recorded CPU time.
                    "cpu_seconds": ("{:.0f}".format(prov["cpu_seconds"])
                                    if "cpu_seconds" in prov else ""),
                })
                rows.append(row)
        with open(os.path.join(study_dir, "curves", case["case"] + ".csv"), "w",
                  newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["strain", "normalized_stress", "solid_fraction", "coordination"])
            for r in curve:
                w.writerow(["{:.3f}".format(r[0])] + ["{:.5g}".format(v) for v in r[1:]])
    if rows:
        with open(os.path.join(study_dir, "windows.csv"), "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    print("{}: {} completed cases exported".format(study_dir, len(rows)))
    return 0


def table(studies):
    print("| case | c (default fit) | c [0.1, 0.5] | c [0.05, 0.3] | (σ_y − p)/p final | φ prepared → Δφ "
          "| Z prepared | β_b (last) | Melement-steps, wall s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for item in studies:
        study, _, pick = item.partition(":")
        with open(os.path.join(study, "summary.csv")) as fh:
            summary = {r["case"]: r for r in csv.DictReader(fh)}
        with open(os.path.join(study, "windows.csv")) as fh:
            windows = list(csv.DictReader(fh))
        for w in windows:
            if pick and pick not in w["case"]:
                continue
            s = summary[w["case"]]
            beta = w["beta_b_by_strain"].split()[-1].split(":")[1] if w["beta_b_by_strain"] else "–"
            wall = float(w["wall_seconds"])
            cost = ("{:.0f}, {:.0f}".format(float(w["steps"]) * float(w["elements"]) / 1e6, wall)
                    if w.get("elements") else "–, {:.0f}".format(wall))
            print("| {} | {:.2f} {} | {:.2f} | {:.2f} | {:.2f} | {:.3f} → {:+.3f} | {:.2f} | {} | {} |".format(
                w["case"], float(s["power_law_c"]), s["regime"][0].upper(), float(w["c_0.1_0.5"]),
                float(w["c_0.05_0.3"]), float(w["final_normalized_stress"]),
                float(w["prepared_solid_fraction"]), float(w["solid_fraction_change"]),
                float(w["prepared_coordination"]), beta, cost))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    e = sub.add_parser("export", help="compact results of a sweep folder")
    e.add_argument("sweep_dir")
    e.add_argument("study_dir")
    e.add_argument("--fiberdem", default=default_binary(), help="the fiberdem binary")
    t = sub.add_parser("table", help="Markdown rows of exported studies")
    t.add_argument("studies", nargs="+", help="STUDY_DIR or STUDY_DIR:CASE_SUBSTRING")
    args = ap.parse_args()
    if args.command == "table":
        return table(args.studies)
    if args.command == "export":
        return export(args.sweep_dir, args.study_dir, args.fiberdem)
    return 2


if __name__ == "__main__":
    sys.exit(main())
