"""A result file read while `fiberdem run` writes it: configs/smoke.yaml (compressed more
slowly, so that the compression lasts a few seconds) runs in the background while this test
reads its file again and again through tools/live_result.py, and opens it with plain h5py,
with HDF5_USE_FILE_LOCKING unset; tools/plot_triaxial.py --watch redraws it meanwhile. Every
read must succeed with equal-length series, the strain must grow from read to read, and the
watcher must stop by itself when the file says the run finished.

usage (ctest does this): test_live_read.py FIBERDEM_BINARY SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(sys.argv[2], "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import h5py  # noqa: E402
import live_result  # noqa: E402
import numpy as np  # noqa: E402


def main():
    binary, source = sys.argv[1], sys.argv[2]
    os.environ.pop("HDF5_USE_FILE_LOCKING", None)  # the readers must not need it
    check = Checks()

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "smoke.h5")
        figure = os.path.join(tmp, "watch.png")
        run = subprocess.Popen(
            [binary, "run", os.path.join(source, "configs", "smoke.yaml"), "--out", tmp, "--quiet",
             "--threads", "1", "--set", "triaxial.compression_strain_rate=0.5"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        while run.poll() is None and not os.path.exists(path):
            time.sleep(0.05)
        watcher = subprocess.Popen(
            [sys.executable, os.path.join(source, "tools", "plot_triaxial.py"), "--watch", path,
             "--interval", "0.5", "-o", figure],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

        def sample(f):
            ts = f["timeseries"] if "timeseries" in f else {}
            strain = ts["strain"][:] if "strain" in ts else np.array([])
            stress = ts["stress_axial"][:] if "stress_axial" in ts else np.array([])
            return strain, stress, live_result.finished(f)

        reads, plain_opens, strains, errors = 0, 0, [], []
        while run.poll() is None:
            try:
                strain, stress, _ = live_result.read(path, sample)
                reads += 1
                check(len(strain) == len(stress), "read {}: strain and stress of equal length".format(reads))
                if len(strain):
                    check(np.all(np.isfinite(strain)) and np.all(np.diff(strain) > 0),
                          "read {}: the strain so far is finite and increasing".format(reads))
                    strains.append(strain[-1])
                # Plain h5py, no retry: the writer holds no lock, so the open succeeds.
                with h5py.File(path, "r") as f:
                    plain_opens += "provenance" in f
            except Exception as e:  # every read during the run must succeed
                errors.append("{}: {}".format(type(e).__name__, e))
            time.sleep(0.25)
        out, err = run.communicate()
        check(run.returncode == 0, "run exit status {}: {}".format(run.returncode, err[-2000:]))
        check(not errors, "reads during the run failed: {}".format(errors[:3]))
        check(reads >= 5, "read the running file at least 5 times, got {}".format(reads))
        check(plain_opens == reads, "plain h5py opened it {} of {} times".format(plain_opens, reads))
        during = [s for s in strains if s < 0.15 - 1e-3]
        check(len(during) >= 3, "at least 3 reads during the compression, got {}".format(len(during)))
        check(len(during) >= 2 and during[-1] > during[0], "the strain grows between reads: {}".format(
            during[:1] + during[-1:]))
        check(all(b >= a for a, b in zip(strains, strains[1:])), "the strain never goes back")
        strain, _, finished = live_result.read(path, sample)
        check(finished and abs(strain[-1] - 0.15) < 1e-3, "the finished file reaches final_strain")
        try:
            w_out, w_err = watcher.communicate(timeout=120)
        except subprocess.TimeoutExpired:
            watcher.kill()
            w_out, w_err = watcher.communicate()
            check(False, "plot_triaxial.py --watch did not stop when the run finished")
        lines = w_out.splitlines()
        check(watcher.returncode == 0, "--watch exit status {}: {}".format(watcher.returncode, w_err[-2000:]))
        check(len(lines) >= 2 and lines[-1].endswith("(finished)"),
              "--watch redrew as the run went and stopped at its end: {}".format(lines[-3:]))
        check(os.path.getsize(figure) > 0, "--watch wrote the figure")
        # --max-updates ends the watch of a run that has not finished (a copy of the file
        # marked running again): two figures, neither of them final.
        stale = os.path.join(tmp, "stale.h5")
        with open(path, "rb") as src, open(stale, "wb") as dst:
            dst.write(src.read())
        with h5py.File(stale, "r+") as f:
            f["provenance"].attrs["status"] = "running"
        two = subprocess.run([sys.executable, os.path.join(source, "tools", "plot_triaxial.py"), "--watch",
                              stale, "--max-updates", "2", "--interval", "0", "-o", figure],
                             capture_output=True, text=True, timeout=120)
        two_lines = two.stdout.splitlines()
        check(two.returncode == 0 and len(two_lines) == 2 and "finished" not in two.stdout,
              "--max-updates 2 on a running file: two figures, got {}".format(two_lines))
    return check.exit_status("live read OK: {} reads during the run, strain {:.4f} .. {:.4f}".format(
        reads, strains[0] if strains else 0, strains[-1] if strains else 0))


if __name__ == "__main__":
    sys.exit(main())
