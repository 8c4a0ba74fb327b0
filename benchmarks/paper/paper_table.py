#!/usr/bin/python3
"""The numbers docs/reproduction.md compares with the paper, from run.h5 files.

    /usr/bin/python3 benchmarks/paper/paper_table.py RUN_DIR_OR_H5 [...] [--csv FILE]

For each run: status, simulated end time, wall time, peak |tip x| and its time,
the times of the first five peaks of |tip x| (the same prominence rule as
tools/plot.py, which makes the snapshots at those peaks), the period read from
them (the peaks of |x| alternate in sign, so one period spans two peak
intervals: T = 2 (t_5 - t_1) / 4, the paper's way: 0.16 .. 1.30 s gives 0.57 s),
and the extremes of the wall water levels. Only the series present are used.
"""

import argparse
import csv
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from plot import local_maxima, text  # noqa: E402  (one peak rule for figures and tables)

N_PEAKS = 5


def refine_peak(t, y, k):
    """Time and value of the parabola through samples k-1, k, k+1 (sub-sample peak)."""
    if k <= 0 or k >= len(y) - 1:
        return float(t[k]), float(y[k])
    y0, y1, y2 = y[k - 1], y[k], y[k + 1]
    den = y0 - 2.0 * y1 + y2
    if den == 0.0:
        return float(t[k]), float(y1)
    s = 0.5 * (y0 - y2) / den
    h = 0.5 * (t[k + 1] - t[k - 1])
    return float(t[k] + s * h), float(y1 - 0.25 * (y0 - y2) * s)


def analyse(path):
    h5 = path if path.endswith(".h5") else os.path.join(path, "run.h5")
    row = {"run": os.path.basename(os.path.dirname(os.path.abspath(h5)))}
    with h5py.File(h5, "r") as f:
        meta = f["/meta"].attrs
        row["status"] = text(meta.get("status", "unknown")).split(":")[0]
        row["wall_s"] = float(meta["wall_time_s"]) if "wall_time_s" in meta else float("nan")
        ts = f["/timeseries"]
        t = ts["time"][:]
        row["t_end"] = float(t[-1]) if len(t) else float("nan")
        if "n_steps" in f["/meta"]:
            row["n_steps"] = int(f["/meta/n_steps"][()])
        if "tip_displacement_x" in ts:
            x = ts["tip_displacement_x"][:]
            k = int(np.argmax(np.abs(x)))
            tk, ak = refine_peak(t, np.abs(x), k)
            row["peak_tip_x_m"] = ak
            row["peak_tip_x_time_s"] = tk
            peaks = local_maxima(t, np.abs(x), N_PEAKS)
            refined = [refine_peak(t, np.abs(x), int(np.searchsorted(t, p))) for p in peaks]
            for i, (tp, _) in enumerate(refined):
                row[f"peak{i + 1}_time_s"] = tp
            if len(refined) >= 2:
                row["period_s"] = 2.0 * (refined[-1][0] - refined[0][0]) / (len(refined) - 1)
        if "tip_displacement_y" in ts:
            y = ts["tip_displacement_y"][:]
            row["min_tip_y_m"] = float(np.min(y))
        for side in ("left", "right"):
            name = f"water_level_{side}"
            if name in ts:
                w = ts[name][:]
                row[f"{name}_max_m"] = float(np.max(w))
                row[f"{name}_max_time_s"] = float(t[int(np.argmax(w))])
                row[f"{name}_min_m"] = float(np.min(w))
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run folders or run.h5 files")
    ap.add_argument("--csv", help="also write the rows to this CSV file")
    args = ap.parse_args(argv)
    rows = [analyse(p) for p in args.runs]
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    for r in rows:
        print(r["run"])
        for k in keys[1:]:
            if k in r:
                v = r[k]
                print(f"  {k:28s} {v:.5g}" if isinstance(v, float) else f"  {k:28s} {v}")
    if args.csv:
        with open(args.csv, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=keys)
            w.writeheader()
            for r in rows:
                w.writerow(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
