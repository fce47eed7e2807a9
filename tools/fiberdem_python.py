"""Finds a Python interpreter that has h5py, numpy and matplotlib.

On Debian the python3-* packages belong to /usr/bin/python3, while the python3 first on
PATH may be another interpreter (pyenv, conda) that cannot see them. Every fiberdem tool
imports this module first: if the modules are missing here it re-executes the script
with /usr/bin/python3, and if they are missing there too it says what to install.
Only the standard library is used in this file.
"""
import importlib.util
import os
import sys

REQUIRED = ("h5py", "numpy", "matplotlib")
SYSTEM_PYTHON = "/usr/bin/python3"


def missing_modules():
    return [m for m in REQUIRED if importlib.util.find_spec(m) is None]


def ensure_modules():
    missing = missing_modules()
    if not missing:
        return
    here = os.path.realpath(sys.executable)
    if (os.path.exists(SYSTEM_PYTHON) and os.path.realpath(SYSTEM_PYTHON) != here
            and not os.environ.get("FIBERDEM_PYTHON_REEXEC")):
        os.environ["FIBERDEM_PYTHON_REEXEC"] = "1"
        os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON] + sys.argv)
    sys.stderr.write(
        "fiberdem tools: this Python ({}) lacks {}.\n"
        "Install them with scripts/install-deps (Debian: apt-get install {}).\n".format(
            sys.executable, ", ".join(missing), " ".join("python3-" + m for m in missing)))
    sys.exit(2)
