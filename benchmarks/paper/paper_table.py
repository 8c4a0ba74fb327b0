#!/usr/bin/python3
"""The numbers docs/reproduction.md compares with the paper, from run.h5 files.

    /usr/bin/python3 benchmarks/paper/paper_table.py RUN_DIR_OR_H5 [...] [--csv FILE]

For each run: status, simulated end time, wall time (and per step), peak |tip x| and its time,
the times of the first five peaks of |tip x| (the same prominence rule as
tools/plot.py, which makes the snapshots at those peaks), the period read from
them (the peaks of |x| alternate in sign, so one period spans two peak
intervals: T = 2 (t_5 - t_1) / 4, the paper's way: 0.16 .. 1.30 s gives 0.57 s),
the extremes of the wall water levels and their first three crests. Only the series present are used.
A run that is still going is read up to its last flush.
"""

import argparse
import csv
import os
import sys

import numpy as np
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seiche_results import local_maxima, open_run, text  # noqa: E402  (one peak rule for figures and tables)

N_PEAKS = 5
N_LEVEL_PEAKS = 3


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


def analyse(path, until=None):
    h5 = path if path.endswith(".h5") else os.path.join(path, "run.h5")
    row = {"run": os.path.basename(os.path.dirname(os.path.abspath(h5)))}
    with open_run(h5) as f:
        meta = f["/meta"].attrs
        row["status"] = text(meta.get("status", "unknown")).split(":")[0]
        scene = yaml.safe_load(text(meta["scene"])) if "scene" in meta else {}
        fluid = scene.get("fluid") or {}
        if fluid:
            row["dx_m"] = float(fluid.get("dx", float("nan")))
            row["alpha"] = float((fluid.get("viscosity") or {}).get("alpha", float("nan")))
        if "fluid_sound_speed" in f["/meta"]:
            row["c0_m_s"] = float(f["/meta/fluid_sound_speed"][()])
        row["wall_s"] = float(meta["wall_time_s"]) if "wall_time_s" in meta else float("nan")
        ts = f["/timeseries"]
        t = ts["time"][:]
        n = len(t) if until is None else int(np.searchsorted(t, until, side="right"))
        t = t[:n]
        row["t_end"] = float(t[-1]) if len(t) else float("nan")
        if "n_steps" in f["/meta"]:
            row["n_steps"] = int(f["/meta/n_steps"][()])
            row["wall_ms_per_step"] = 1e3 * row["wall_s"] / max(row["n_steps"], 1)
        if "tip_displacement_x" in ts:
            x = ts["tip_displacement_x"][:n]
            k = int(np.argmax(np.abs(x)))
            tk, ak = refine_peak(t, np.abs(x), k)
            row["peak_tip_x_m"] = ak
            row["peak_tip_x_time_s"] = tk
            peaks = local_maxima(t, np.abs(x), N_PEAKS)
            refined = [refine_peak(t, np.abs(x), int(np.searchsorted(t, p))) for p in peaks]
            for i, (tp, ap) in enumerate(refined):
                row[f"peak{i + 1}_time_s"] = tp
                row[f"peak{i + 1}_abs_m"] = ap
            if len(refined) >= 2:
                row["period_s"] = 2.0 * (refined[-1][0] - refined[0][0]) / (len(refined) - 1)
        if "tip_displacement_y" in ts:
            y = ts["tip_displacement_y"][:n]
            row["min_tip_y_m"] = float(np.min(y))
        for side in ("left", "right"):
            name = f"water_level_{side}"
            if name in ts:
                w = ts[name][:n]
                row[f"{name}_max_m"] = float(np.max(w))
                row[f"{name}_max_time_s"] = float(t[int(np.argmax(w))])
                row[f"{name}_min_m"] = float(np.min(w))
                # Fig. 10 compares the first crests: maxima of the rise above the initial level
                for i, tp in enumerate(local_maxima(t, w - w[0], N_LEVEL_PEAKS)):
                    row[f"{name}_peak{i + 1}_time_s"] = tp
                    row[f"{name}_peak{i + 1}_m"] = float(w[int(np.searchsorted(t, tp))])
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run folders or run.h5 files")
    ap.add_argument("--until", type=float, help="use only the rows up to this time (s): compare runs of different length")
    ap.add_argument("--csv", help="also write the rows to this CSV file")
    ap.add_argument("--markdown", action="store_true",
                    help="print one Markdown table (peaks, period, wall time) instead of the list")
    ap.add_argument("--convergence-plot", help="PNG: peak |tip x| and first peak time against dx, with wall times")
    args = ap.parse_args(argv)
    rows = [analyse(p, args.until) for p in args.runs]
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    if args.markdown:
        print_markdown(rows)
    for r in rows if not args.markdown else []:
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
    if args.convergence_plot:
        plot_convergence([r for r in rows if "dx_m" in r and "peak_tip_x_m" in r], args.convergence_plot)
    return 0


def print_markdown(rows):
    """The columns docs/reproduction.md quotes: mm, s, ms."""
    def f(r, key, scale=1.0, fmt="{:.3f}"):
        return fmt.format(r[key] * scale) if key in r and np.isfinite(r[key]) else "-"
    print("| run | status (reached) | largest abs(tip x) mm | at s | peak times s | first peak mm | period s "
          "| wall s | steps | ms/step |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        times = ", ".join(f(r, f"peak{i}_time_s") for i in range(1, N_PEAKS + 1) if f"peak{i}_time_s" in r)
        print(f"| {r['run']} | {r['status']} ({f(r, 't_end', fmt='{:.2f}')} s) | {f(r, 'peak_tip_x_m', 1e3, '{:.2f}')} "
              f"| {f(r, 'peak_tip_x_time_s')} | {times} | {f(r, 'peak1_abs_m', 1e3, '{:.2f}')} | {f(r, 'period_s')} "
              f"| {f(r, 'wall_s', fmt='{:.0f}')} | {r.get('n_steps', '-')} | {f(r, 'wall_ms_per_step', fmt='{:.2f}')} |")


def variant(row):
    """'' for a run with the scene's alpha (1) and automatic c0 (10 sqrt(g H), about 9.9 m/s), else what differs."""
    parts = []
    if np.isfinite(row.get("alpha", 1.0)) and abs(row.get("alpha", 1.0) - 1.0) > 1e-12:
        parts.append(f"alpha {row['alpha']:g}")
    if "c0_m_s" in row and abs(row["c0_m_s"] - 9.9045) > 0.05:
        parts.append(f"c0 {row['c0_m_s']:g} m/s")
    return ", ".join(parts)


def plot_convergence(rows, png):
    """Peak |tip x| and first peak time against dx (line: the scene's alpha and c0; markers: other
    alpha or c0); each point labelled with its wall time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = sorted(rows, key=lambda r: r["dx_m"])
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.4))
    for ax, key, label in ((axes[0], "peak_tip_x_m", "peak |tip x| (mm)"),
                           (axes[1], "peak1_time_s", "first peak time (s)")):
        groups = {}
        for r in rows:
            if key in r:
                groups.setdefault(variant(r), []).append(r)
        for i, (name, group) in enumerate(sorted(groups.items())):
            xs = [1e3 * r["dx_m"] for r in group]
            ys = [r[key] * (1e3 if key.endswith("_m") else 1.0) for r in group]
            ax.plot(xs, ys, "o-" if not name else "s^vDP"[i % 5], label=name or "alpha 1, c0 9.9 m/s")
            for x, y, r in zip(xs, ys, group):
                wall = f"{r['wall_s'] / 60:.1f} min" if np.isfinite(r["wall_s"]) else "unfinished"
                if r["status"] != "completed":
                    wall += f", stopped at {r['t_end']:.2f} s"
                ax.annotate(wall, (x, y), textcoords="offset points", xytext=(-6 if name else 4, 10 - 10 * i),
                            ha="right" if name else "left", fontsize=7)
        ax.set_xlabel("dx (mm)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("pulse_c1_wet against particle spacing, viscosity and sound speed (labels: wall time)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
