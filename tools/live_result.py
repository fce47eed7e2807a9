"""Reading a fiberdem result file, also while `fiberdem run` is writing it.

The run holds no HDF5 file lock on its result file and flushes it after every complete
sample, so a reader opening it sees the file as of the last flush: every series of a group
with the same number of rows (docs/file-format.md, "Reading a running result"). Only while a
flush is in progress can an open or a read fail or see series of unequal lengths; read()
then tries again a little later. Nothing here needs HDF5_USE_FILE_LOCKING.

    data = live_result.read(path, lambda f: f["timeseries/strain"][:])
"""
import time

import h5py


class Inconsistent(Exception):
    """The file was caught in the middle of a flush (series of unequal length)."""


def check_lengths(group):
    """Raises Inconsistent unless every 1-D and N-D dataset directly in group has the same
    number of rows (a flushed sample appends one row to each)."""
    rows = {len(group[name]) for name in group if isinstance(group[name], h5py.Dataset)}
    if len(rows) > 1:
        raise Inconsistent("{}: series of {} rows".format(group.name, sorted(rows)))


def read(path, reader, attempts=20, delay=0.05):
    """reader(h5py.File) on a consistent state of the file: the time series groups are
    checked for equal lengths first. Retries `attempts` times, `delay` s apart (doubling),
    on a failed open or read; raises the last error after that."""
    last = None
    for _ in range(attempts):
        try:
            with h5py.File(path, "r") as f:
                for group in ("timeseries", "preparation"):
                    if group in f:
                        check_lengths(f[group])
                return reader(f)
        except (OSError, KeyError, ValueError, RuntimeError, Inconsistent) as e:
            last = e
            time.sleep(delay)
            delay = min(2 * delay, 1.0)
    raise last


def status(f):
    """The run's status attribute: running, completed, interrupted or failed: <reason>."""
    s = f["provenance"].attrs.get("status", "running")
    return s.decode() if isinstance(s, bytes) else str(s)


def finished(f):
    """True once the run has ended, however (the file will not change any more)."""
    return status(f) != "running"
