#!/usr/bin/python3
"""Water at rest beside a structure at rest: does it stay at rest?

For each run: the water's kinetic energy at chosen times, the share of it
within a distance of the structure's middle (the last five particle
snapshots), and the mean number of invaders (particles the contact put
back) per step. With --plot, the first run's particles near the structure
at chosen times, coloured by the pressure's departure from hydrostatic and
with their velocities as arrows.

    /usr/bin/python3 benchmarks/ladder/still_structure.py RUN1 [RUN2 ...] \
        [--centre 0.15] [--near 0.015] [--times 1.4,2,3.2,4] [--plot OUT.png]

RUN is a run folder (or its run.h5) with particle snapshots
(output.snapshot_interval > 0).
"""
import argparse
import os

import h5py
import numpy as np

G = 9.81


def open_run(path):
    return h5py.File(os.path.join(path, "run.h5") if os.path.isdir(path) else path, "r")


def particle_energy(group, rho0, dx):
    v = group["velocity"][()][:, :2]
    return 0.5 * rho0 * dx * dx * (v ** 2).sum(axis=1)


def summary(path, centre, near, times):
    with open_run(path) as f:
        ts = f["timeseries"]
        t = ts["time"][()]
        ke = ts["kinetic_energy_fluid"][()]
        g = f["fields/particles"]
        keys = sorted(g.keys())
        shares = []
        for k in keys[-5:]:
            x = g[k]["points"][()]
            e = particle_energy(g[k], 1000.0, 1.0)  # the share does not need the mass
            total = e.sum()
            shares.append(e[np.abs(x[:, 0] - centre) < near].sum() / total if total > 0 else 0.0)
        inv = ts["n_invaders"][()].mean() if "n_invaders" in ts else float("nan")
        at = [ke[min(np.searchsorted(t, tt), len(t) - 1)] for tt in times]
        return t[-1], at, float(np.mean(shares)), inv


def plot(path, times, centre, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open_run(path) as f:
        g = f["fields/particles"]
        keys = sorted(g.keys())
        snap_t = np.array([g[k].attrs["time"] for k in keys])
        walls = [k for k in f["fields"].keys() if k != "particles"]
        depth = None
        fig, axes = plt.subplots(1, len(times), figsize=(3.2 * len(times), 4.6), squeeze=False,
                                 constrained_layout=True)
        for ax, tw in zip(axes[0], times):
            k = keys[int(np.argmin(np.abs(snap_t - tw)))]
            x = g[k]["points"][()]
            v = g[k]["velocity"][()][:, :2]
            p = g[k]["pressure"][()]
            if depth is None:
                depth = x[:, 1].max()
            anomaly = p - 1000.0 * G * (depth - x[:, 1])
            sc = ax.scatter(x[:, 0], x[:, 1], c=anomaly, s=6, cmap="RdBu_r", vmin=-300, vmax=300)
            ax.quiver(x[:, 0], x[:, 1], v[:, 0], v[:, 1], scale=2.0, width=0.004)
            for w in walls:
                wk = sorted(f["fields"][w].keys())
                wt = np.array([f["fields"][w][q].attrs.get("time", 0.0) for q in wk])
                pts = f["fields"][w][wk[int(np.argmin(np.abs(wt - tw)))]]["points"][()]
                ax.fill(pts[:, 0], pts[:, 1], color="0.55", zorder=3)
            ax.set_xlim(centre - 0.03, centre + 0.03)
            ax.set_ylim(0.0, depth + 0.005)
            ax.set_aspect("equal")
            ax.set_title(f"t = {g[k].attrs['time']:.2f} s", fontsize=10)
            ax.set_xlabel("x (m)")
        axes[0][0].set_ylabel("y (m)")
        cb = fig.colorbar(sc, ax=axes[0].tolist(), shrink=0.8)
        cb.set_label("p - rho g (H - y) (Pa)")
        fig.savefig(out, dpi=90)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--centre", type=float, default=0.15, help="x of the structure's middle (m)")
    ap.add_argument("--near", type=float, default=0.015, help="half-width of the band counted as near (m)")
    ap.add_argument("--times", default="1,2,3,4")
    ap.add_argument("--plot", default=None)
    a = ap.parse_args()
    times = [float(s) for s in a.times.split(",")]
    head = " | ".join(f"KE at {tt:g} s (J/m)" for tt in times)
    print(f"| run | {head} | share within +-{a.near * 1000:g} mm of x = {a.centre:g} m | invaders per step |")
    print("| --- |" + " ---: |" * (len(times) + 2))
    for r in a.runs:
        t_end, at, share, inv = summary(r, a.centre, a.near, times)
        cells = " | ".join(f"{e:.1e}" for e in at)
        print(f"| {os.path.basename(os.path.normpath(r))} (to {t_end:.2f} s) | {cells} | {share:.2f} | {inv:.2f} |")
    if a.plot:
        plot(a.runs[0], times, a.centre, a.plot)


if __name__ == "__main__":
    main()
