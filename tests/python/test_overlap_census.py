"""tools/overlap_census.py against geometry it can be checked on by hand, then against the
run's own interpenetration monitor: on a short triaxial compression its largest overlap at
every snapshot must equal /timeseries/overlap_max at the same strain, which the run computes
with the contact code's geometry (two implementations, one answer).

usage (ctest does this): test_overlap_census.py FIBERDEM_BINARY SOURCE_DIR
"""
import math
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
import overlap_census  # noqa: E402

H, R = 3e-3, 1e-3  # element half length and radius: d = 2 mm
ALONG_X = (math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0)  # e_z turned onto e_x
ALONG_Y = (math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0)
ALONG_Z = (1.0, 0.0, 0.0, 0.0)

# Fiber A: two elements along x, joint at the origin. B crosses A's second element 1.5 mm
# above its axis (overlap 0.5 mm = 0.25 d, along the sides); C stands on A's first element
# with its free end 1.3 mm above the axis (0.35 d, a free end); D crosses A at the joint
# 1.5 mm below it (0.25 d with each element of the joint).
ELEMENTS = [
    ((-H, 0, 0), ALONG_X),
    ((H, 0, 0), ALONG_X),
    ((H, 0, 1.5e-3), ALONG_Y),
    ((-H, 0, 1.3e-3 + H), ALONG_Z),
    ((0, 0, -1.5e-3), ALONG_Y),
]
FIRST = [0, 2, 3, 4, 5]
EXPECTED = {"pairs": 4, "over_0.1d": 4, "over_0.2d": 4, "over_0.3d": 1, "deep_joint_both": 0,
            "deep_joint_one": 2, "deep_free_end": 1, "deep_sides": 1}

RUN = """name: census
experiment: triaxial
fibers: {diameter: 2.4e-3, aspect_ratio: 10, elements_per_fiber: auto, count: 40}
triaxial: {confining_pressure: 3.0e4, initial_solid_fraction: 0.08, compression_strain_rate: 2.0,
           final_strain: 0.12, preparation_damping: 20.0}
output: {sample_strain: 0.01, snapshot_strain: 0.05, thermo_interval: 100000}
"""


def main():
    binary, source = sys.argv[1], sys.argv[2]
    check = Checks()

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "hand.h5")
        with h5py.File(path, "w") as f:
            f["elements/half_length"] = np.full(len(ELEMENTS), H)
            f["elements/radius"] = np.full(len(ELEMENTS), R)
            f["fibers/first_element"] = np.array(FIRST)
            g = f.create_group("snapshots/0")
            g["positions"] = np.array([p for p, _ in ELEMENTS])
            g["orientations"] = np.array([q for _, q in ELEMENTS])
            g.attrs["strain"] = 0.0
        with h5py.File(path, "r") as f:
            row = overlap_census.census(f)[0]
        for key, value in EXPECTED.items():
            check(row[key] == value, f"hand-made scene: {key} = {row[key]}, expected {value}")
        # The scene's overlaps are exact in mm; 1e-12 d leaves room for round-off only.
        check(abs(row["max_over_d"] - 0.35) < 1e-12, f"largest overlap {row['max_over_d']} d, expected 0.35")

        # A compression at 30 kPa, so that fibers overlap measurably.
        config = os.path.join(tmp, "census.yaml")
        with open(config, "w") as out:
            out.write(RUN.replace("output: {", f"output: {{directory: {tmp}, "))
        subprocess.run([binary, "run", config, "--quiet"], check=True)
        with h5py.File(os.path.join(tmp, "census.h5"), "r") as f:
            rows = overlap_census.census(f)
            strain = f["timeseries/strain"][:]
            monitor = f["timeseries/overlap_max"][:]
        check(len(rows) >= 3, f"{len(rows)} snapshots, expected 3 (strain 0, 0.05, 0.1)")
        for r in rows:
            k = int(np.argmin(np.abs(strain - r["strain"])))
            check(abs(strain[k] - r["strain"]) < 1e-12, f"no sample at the snapshot strain {r['strain']}")
            check(r["pairs"] > 0, f"no overlapping pairs at strain {r['strain']}")
            # Both take r_i + r_j - |Q - P| at the same closest points in doubles, by other
            # arithmetic: they may differ by round-off (relative ~1e-15), amplified where the
            # segments are nearly parallel; 1e-9 relative is far above that and far below any
            # real disagreement (a missed pair or a wrong closest point moves it by > 1e-6).
            check(abs(r["max_over_d"] - monitor[k]) <= 1e-9 * max(monitor[k], 1e-12),
                  f"strain {r['strain']:.4f}: census {r['max_over_d']:.12g} d, monitor {monitor[k]:.12g} d")
    return check.exit_status("overlap census: hand-made scene and run monitor agree")


if __name__ == "__main__":
    sys.exit(main())
