#!/usr/bin/python3
"""Writes the stored reference of tests/paper/test_pulse_c1_wet.cc from a run.

Regenerate (from the repository root, with a build in build/):

    build/bin/seiche run configs/paper/pulse_c1_wet.yaml --output /tmp/ref_c1 \\
        --set fluid.dx=0.003 --set time.end=1.0 --set fluid.threads=1 \\
        --set output.snapshot_interval=0 --quiet
    /usr/bin/python3 tests/paper/make_reference.py /tmp/ref_c1/run.h5 \\
        > tests/paper/reference/pulse_c1_wet_dx3mm_1s.csv

The tip history is sampled every 5 ms (linear interpolation of the recorded
rows), enough to follow the plate's 0.5 s oscillation and small enough to read.
An optional second argument cuts the history at that time (s): a longer run of
the same scene is identical up to its end (the end time only clamps the last
step; checked bit for bit, docs/reproduction.md), so its first second serves.
"""

import sys

import h5py
import numpy as np


def main(path, until=None):
    with h5py.File(path, "r") as f:
        meta = f["/meta"].attrs
        t = f["/timeseries/time"][:]
        x = f["/timeseries/tip_displacement_x"][:]
        y = f["/timeseries/tip_displacement_y"][:]
        rev = meta.get("git_revision", b"?")
        rev = rev.decode() if isinstance(rev, bytes) else str(rev)
        status = meta.get("status", b"?")
        status = status.decode() if isinstance(status, bytes) else str(status)
    # A longer run may have stopped later (status failed); its history up to
    # `until` is still that of the shorter run, as long as it covers `until`.
    if status != "completed" and (until is None or t[-1] < until):
        sys.exit(f"make_reference.py: run status is '{status}' and it ends at {t[-1]} s")
    end = t[-1] if until is None else min(t[-1], until)
    grid = np.round(np.arange(0.0, end + 1e-12, 0.005), 6)
    print("# Reference for tests/paper/test_pulse_c1_wet.cc: tip displacement of the plate (m)")
    print("# configs/paper/pulse_c1_wet.yaml --set fluid.dx=0.003 --set time.end=1.0 --set fluid.threads=1 --set output.snapshot_interval=0")
    print(f"# seiche git revision {rev}; regenerate with tests/paper/make_reference.py (see its docstring)")
    print("time,tip_x,tip_y")
    for ti in grid:
        print(f"{ti:.3f},{np.interp(ti, t, x):.9e},{np.interp(ti, t, y):.9e}")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else None)
