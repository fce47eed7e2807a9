"""configs/smoke.yaml through the real binary: the triaxial result file has every contract
dataset with physically sane values, the XDMF file is written, and the figure tool runs.

usage (ctest does this): test_triaxial_smoke.py FIBERDEM_BINARY SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(sys.argv[2], "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import h5py  # noqa: E402
import numpy as np  # noqa: E402

SERIES = ["time", "strain", "stress_axial", "stress_lateral", "solid_fraction", "coordination",
          "kinetic_energy"]


def main():
    binary, source = sys.argv[1], sys.argv[2]
    check = Checks()

    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.run([binary, "run", os.path.join(source, "configs", "smoke.yaml"),
                               "--out", tmp, "--quiet", "--threads", "1"],
                              capture_output=True, text=True)
        check(proc.returncode == 0, "run exit status {}: {}".format(proc.returncode, proc.stderr[-2000:]))
        path = os.path.join(tmp, "smoke.h5")
        with h5py.File(path, "r") as f:
            p = 1.0e4
            # Every dataset and attribute of the contract (docs/file-format.md, "Result file (HDF5)").
            check("config" in f.attrs and "experiment: triaxial" in f.attrs["config"], "/config attribute")
            for a in ["version", "git_hash", "seed", "threads", "wall_seconds", "cpu_seconds", "time_step",
                      "steps", "elements", "started", "finished"]:
                check(a in f["provenance"].attrs, "/provenance attribute " + a)
            ts = f["timeseries"]
            for name in SERIES:
                check(name in ts, "/timeseries/" + name)
            n = len(ts["strain"])
            for name in SERIES:
                if name in ts:
                    v = ts[name][:]
                    check(v.shape == (n,) and np.all(np.isfinite(v)), name + ": one finite value per sample")
            strain = ts["strain"][:]
            check(n > 50, "samples every 0.002 of strain to 0.15, got {}".format(n))
            check(np.all(np.diff(strain) > 0), "strain increases monotonically")
            check(abs(strain[0]) < 1e-12 and abs(strain[-1] - 0.15) < 1e-3,
                  "strain from 0 to final_strain, got {} .. {}".format(strain[0], strain[-1]))
            check(np.all(np.diff(ts["time"][:]) > 0), "time increases")
            check(np.all(ts["stress_axial"][:] > 0) and np.all(ts["stress_lateral"][:] > 0),
                  "positive stresses")
            phi = ts["solid_fraction"][:]
            check(np.all((phi > 0) & (phi < 0.74)), "solid fraction in (0, 0.74)")
            check(np.all(ts["coordination"][:] >= 0) and ts["coordination"][-1] > 0, "coordination >= 0")
            check(np.all(ts["kinetic_energy"][:] >= 0), "kinetic energy >= 0")
            # Prepared at rest: the first sample has every servo wall near p (the criterion
            # is 2 %; 5 % leaves room for the step between the last check and the sample).
            check(abs(ts["stress_axial"][0] - p) / p < 0.05, "axial stress at p after preparation")
            # The lateral walls hold p on average during compression (measured +0.06 %; the
            # issue's criterion is 2 %, for each wall).
            walls = ts["wall_stress"][:]
            for w, wall in enumerate(["x_min", "x_max", "y_min", "y_max"]):
                m = walls[:, 2 + w].mean()
                check(abs(m - p) / p < 0.02, "lateral wall {} holds p on average, mean {}".format(wall, m))
            check(np.allclose(ts["stress_lateral"][:], walls[:, 2:].mean(axis=1), rtol=1e-12),
                  "stress_lateral is the mean of the four lateral walls")
            check(np.allclose(ts["stress_axial"][:], walls[:, 1], rtol=1e-12), "stress_axial is the top wall")
            # The axial stress rises above p under compression (deviatoric stress > 0).
            check(ts["stress_axial"][-1] > 1.2 * p, "axial stress above p at the end")
            fibers, elements = 50, 200
            first = f["fibers"]["first_element"][:]
            check(len(first) == fibers + 1 and first[0] == 0 and first[-1] == elements, "/fibers/first_element")
            check(np.allclose(f["elements"]["radius"][:], 1.2e-3) and f["elements"]["half_length"].shape == (elements,),
                  "/elements/radius, /elements/half_length")
            for name, cols in [("positions", 3), ("orientations", 4), ("velocities", 3), ("angular_velocities", 3)]:
                check(f["final"][name].shape == (elements, cols), "/final/" + name)
            q = f["final"]["orientations"][:]
            check(np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-9), "final orientations are unit quaternions")
            check(len(f["bond_forces"]) == 3, "three bond-force samples")
            bond_strains = []
            for k in sorted(f["bond_forces"], key=int):
                fb = f["bond_forces"][k]["axial_normalized"][:]
                check(fb.size == 50 * 3 and np.all(np.isfinite(fb)), "bond forces of every bond")
                check(np.all(np.abs(fb) < 0.5), "bond strains |f_b/(E A)| small (< 0.5)")
                bond_strains.append(f["bond_forces"][k].attrs["strain"])
            check(np.allclose(bond_strains, [0.05, 0.1, 0.15], atol=2e-3), "bond forces at 0.05, 0.1, 0.15: {}".format(bond_strains))
            check("contact_forces" in f and len(f["contact_forces"]) == 3, "contact-force samples")
            check("snapshots" in f and len(f["snapshots"]) >= 3, "snapshots")
            snap_strain = []
            for k in sorted(f["snapshots"], key=int):
                g = f["snapshots"][k]
                check(g["positions"].shape == (elements, 3) and g["orientations"].shape == (elements, 4),
                      "snapshot {} positions/orientations".format(k))
                check("time" in g["positions"].attrs or "time" in g.attrs, "snapshot {} time".format(k))
                snap_strain.append(g["positions"].attrs["strain"] if "strain" in g["positions"].attrs else g.attrs["strain"])
            check(np.all(np.diff(snap_strain) > 0), "snapshot strains increase")
            check(f["provenance"].attrs["status"] == "completed", "status completed")
        xdmf = os.path.join(tmp, "smoke.xdmf")
        check(os.path.exists(xdmf) and "Polyline" in open(xdmf).read(), "XDMF with polylines")
        fig = os.path.join(tmp, "smoke.png")
        plot = subprocess.run([sys.executable, os.path.join(source, "tools", "plot_result.py"), path,
                               "-o", fig], capture_output=True, text=True)
        check(plot.returncode == 0 and os.path.getsize(fig) > 10000, "figure drawn: " + plot.stderr[-500:])
    return check.exit_status("triaxial smoke OK")


if __name__ == "__main__":
    sys.exit(main())
