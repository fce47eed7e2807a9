"""configs/smoke.yaml through the real binary: the triaxial result file has every contract
dataset with physically sane values, the XDMF file is written, and the figure tool runs.

usage (ctest does this): test_triaxial_smoke.py FIBERDEM_BINARY SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(sys.argv[2], "tools"))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import h5py  # noqa: E402
import numpy as np  # noqa: E402

SERIES = ["time", "strain", "stress_axial", "stress_lateral", "solid_fraction", "coordination",
          "kinetic_energy"]


def main():
    binary, source = sys.argv[1], sys.argv[2]
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.run([binary, "run", os.path.join(source, "configs", "smoke.yaml"),
                               "--out", tmp, "--quiet", "--threads", "1"],
                              capture_output=True, text=True)
        check(proc.returncode == 0, "run exit status {}: {}".format(proc.returncode, proc.stderr[-2000:]))
        path = os.path.join(tmp, "smoke.h5")
        with h5py.File(path, "r") as f:
            p = 1.0e4
            ts = f["timeseries"]
            for name in SERIES:
                check(name in ts, "/timeseries/" + name)
            strain = ts["strain"][:]
            check(np.all(np.diff(strain) > 0), "strain increases monotonically")
            check(abs(strain[0]) < 1e-12 and abs(strain[-1] - 0.15) < 1e-3,
                  "strain from 0 to final_strain, got {} .. {}".format(strain[0], strain[-1]))
            check(np.all(ts["stress_axial"][:] > 0) and np.all(ts["stress_lateral"][:] > 0),
                  "positive stresses")
            phi = ts["solid_fraction"][:]
            check(np.all((phi > 0) & (phi < 0.74)), "solid fraction in (0, 0.74)")
            # Prepared at rest: the first sample has every servo wall near p.
            check(abs(ts["stress_axial"][0] - p) / p < 0.05, "axial stress at p after preparation")
            lateral = ts["stress_lateral"][:]
            check(abs(lateral.mean() - p) / p < 0.15, "lateral walls hold p on average, mean {}".format(lateral.mean()))
            check(len(f["bond_forces"]) == 3, "three bond-force samples")
            for k in f["bond_forces"]:
                fb = f["bond_forces"][k]["axial_normalized"][:]
                check(fb.size == 50 * 3 and np.all(np.isfinite(fb)), "bond forces of every bond")
            check("contact_forces" in f, "contact-force samples")
            check("snapshots" in f and len(f["snapshots"]) >= 3, "snapshots")
            check(f["provenance"].attrs["status"] == "completed", "status completed")
        xdmf = os.path.join(tmp, "smoke.xdmf")
        check(os.path.exists(xdmf) and "Polyline" in open(xdmf).read(), "XDMF with polylines")
        fig = os.path.join(tmp, "smoke.png")
        plot = subprocess.run([sys.executable, os.path.join(source, "tools", "plot_result.py"), path,
                               "-o", fig], capture_output=True, text=True)
        check(plot.returncode == 0 and os.path.getsize(fig) > 10000, "figure drawn: " + plot.stderr[-500:])
    for msg in failures:
        print("FAILED:", msg)
    print("{} passed, {} failed".format(0 if failures else 1, 1 if failures else 0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
