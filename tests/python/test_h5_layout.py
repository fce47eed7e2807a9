"""A scene run through the real binary writes the contract's HDF5 layout, readable by h5py.

usage (ctest does this): test_h5_layout.py FIBERDEM_BINARY SOURCE_DIR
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

SCENE = """
experiment: scene
name: layout
seed: 7
duration: 0.01
gravity: [0, 0, -9.81]
material: {density: 1261.0, youngs_modulus: 6.35e6, poisson_ratio: 0.45, bond_damping: 0.1}
scene:
  fibers:
    - start: [0, 0, 0]
      end: [0.024, 0, 0]
      diameter: 2.4e-3
      elements: 4
      fixed: [0]
    - nodes: [[0, 0.01, 0], [0.006, 0.01, 0.001], [0.012, 0.01, 0.001]]
      diameter: 2.4e-3
      rest: as_given
output:
  sample_time: 1.0e-3
"""

PROVENANCE = ["version", "git_hash", "seed", "threads", "wall_seconds", "cpu_seconds", "time_step",
              "steps", "elements", "started", "finished"]


def main():
    binary = sys.argv[1]
    check = Checks()

    with tempfile.TemporaryDirectory() as tmp:
        cfg = os.path.join(tmp, "layout.yaml")
        with open(cfg, "w") as fh:
            fh.write(SCENE)
        out = os.path.join(tmp, "out")
        proc = subprocess.run([binary, "run", cfg, "--out", out, "--threads", "2", "--quiet"],
                              capture_output=True, text=True)
        check(proc.returncode == 0, "run exit status {} ({})".format(proc.returncode, proc.stderr))
        path = os.path.join(out, "layout.h5")
        check(proc.stdout.strip() == path, "run prints the result path")
        with h5py.File(path, "r") as f:
            config = f.attrs["config"]
            check(isinstance(config, str) and "experiment: scene" in config, "/config attribute")
            for name in PROVENANCE:
                check(name in f["provenance"].attrs, "/provenance/" + name)
            p = f["provenance"].attrs
            check(p["seed"] == 7, "seed recorded")
            check(p["threads"] == 2, "threads recorded")
            check(p["elements"] == 6, "elements recorded")
            n_samples = len(f["timeseries/time"])
            check(n_samples == 11, "11 samples over 0.01 s at 1e-3 s, got {}".format(n_samples))
            t = f["timeseries/time"][:]
            check(np.all(np.diff(t) > 0) and abs(t[-1] - 0.01) < 1e-9, "time increases to duration")
            check(f["timeseries/kinetic_energy"].shape == (n_samples,), "kinetic_energy")
            check(f["timeseries/positions"].shape == (n_samples, 6, 3), "positions samples x N x 3")
            check(np.all(np.isfinite(f["timeseries/positions"][:])), "positions finite")
            check(list(f["fibers/first_element"][:]) == [0, 4, 6], "first_element")
            check(f["elements/half_length"].shape == (6,), "half_length")
            check(np.allclose(f["elements/radius"][:], 1.2e-3), "radius")
            for name, cols in [("positions", 3), ("orientations", 4), ("velocities", 3),
                               ("angular_velocities", 3)]:
                check(f["final/" + name].shape == (6, cols), "/final/" + name)
            q = f["final/orientations"][:]
            check(np.allclose(np.linalg.norm(q, axis=1), 1.0), "unit quaternions")
            fixed = f["final/positions"][0]
            check(np.allclose(fixed, f["timeseries/positions"][0, 0]), "fixed element stays")
            # The free fiber falls under gravity: g t^2 / 2 = 4.9e-4 m after 0.01 s.
            drop = f["timeseries/positions"][0, 4:, 2] - f["final/positions"][4:, 2]
            check(np.allclose(drop, 0.5 * 9.81 * 0.01 ** 2, rtol=1e-6), "free fall of fiber 2")
    return check.exit_status("h5 layout OK")


if __name__ == "__main__":
    sys.exit(main())
