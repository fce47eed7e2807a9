"""The onset-of-hardening scan of tools/reproduction.py on curves whose local exponent is
known: a power law of exponent a up to a knee strain and b past it, fitted by least squares
in log-log over each window as `fiberdem analyze` fits c.

usage (ctest does this): test_reproduction_onset.py FIBERDEM_BINARY SOURCE_DIR
"""
import os
import sys

sys.path.insert(0, os.path.join(sys.argv[2], "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402
import reproduction  # noqa: E402
import numpy as np  # noqa: E402

W = reproduction.ONSET_HALF_WIDTH


def broken_power_law(a, b, knee):
    """local_c for y = e^a below the knee and knee^a (e/knee)^b above it (continuous)."""
    e = np.linspace(0.001, 1.0, 20000)
    y = np.where(e < knee, e ** a, knee ** a * (e / knee) ** b)

    def local_c(lo, hi):
        m = (e >= lo) & (e <= hi)
        return float(np.polyfit(np.log(e[m]), np.log(y[m]), 1)[0])
    return local_c


def main():
    check = Checks()
    # Hardening past a knee at 0.3: the window's exponent first reaches 1 while it straddles
    # the knee, so the onset lies within one half width of it.
    onset = reproduction.hardening_onset(broken_power_law(0.5, 2.5, 0.3), 0.5)
    check(onset is not None and 0.3 - W <= onset <= 0.3 + W,
          "onset near the knee at 0.3: {}".format(onset))
    # A steeper rise past the knee reaches 1 sooner within the straddling windows.
    steeper = reproduction.hardening_onset(broken_power_law(0.5, 6.0, 0.3), 0.5)
    check(steeper is not None and steeper <= onset, "steeper: {} <= {}".format(steeper, onset))
    # Already hardening at the first window: the onset is the first centre.
    check(reproduction.hardening_onset(broken_power_law(1.5, 1.5, 0.3), 0.5)
          == reproduction.ONSET_FIRST, "hardening from the start")
    # Transitional to the end (b < 1), or a knee whose windows run past the final strain.
    check(reproduction.hardening_onset(broken_power_law(0.5, 0.9, 0.3), 0.5) is None,
          "no onset with exponent 0.9")
    check(reproduction.hardening_onset(broken_power_law(0.5, 2.5, 0.48), 0.5) is None,
          "a knee at 0.48: no window past it fits before 0.5")
    # An invalid fit (NaN) never counts as hardening.
    check(reproduction.hardening_onset(lambda lo, hi: float("nan"), 0.5) is None, "NaN fits")
    # The last window ends at the final strain, not beyond.
    ends = []
    reproduction.hardening_onset(lambda lo, hi: ends.append(hi) or 0.0, 0.5)
    check(abs(max(ends) - 0.5) < 1e-9, "last window ends at 0.5: {}".format(max(ends)))
    return check.exit_status("hardening onset OK")


if __name__ == "__main__":
    sys.exit(main())
