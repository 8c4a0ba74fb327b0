#!/usr/bin/python3
"""The water's load on a structure at rest in still water against exact
hydrostatics (docs/validation.md, "A static test").

For each run: the structure outline's nodal loads (pressure_load plus
contact_load of its `wall_<name>` or `outline_<name>` snapshots) averaged
over [t0, t1], and the same outline's exact hydrostatic loads, rho g (H - y)
on every wetted edge (not those on the floor), lumped to its two nodes as a
linear pressure is, with H the mean of the run's water levels over the
window. Printed: the net force, and the tip-equivalent of the loads on a
cantilever standing at x = 0.15 m (the load at the tip that bends a uniform
linear cantilever's tip as far): 3 / L^3 int_0^L M(eta) (L - eta) d eta,
with M(eta) the moment of the loads above height eta about the bent centre
line there, u(y) = D (3 s^2 - s^3) / 2, s = y / L. D is the plate's mean
tip_displacement_x over the window, or --tip for a rigid wall.

    /usr/bin/python3 benchmarks/ladder/hydrostatic_load.py RUN [RUN ...] --t0 1 --t1 3 [--tip D] [--length 0.08]

The outline's nodes are taken in their stored order, counter-clockwise
(as a rigid wall's polygon and a plate's outline are).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seiche_results import Run  # noqa: E402

RHO, G, X_BASE = 1000.0, 9.81, 0.15


def exact_loads(points, level):
    """Hydrostatic nodal loads (N/m) on the closed outline `points` (n x 2, counter-clockwise)."""
    n = len(points)
    loads = np.zeros((n, 2))
    for a in range(n):
        b = (a + 1) % n
        pa, pb = points[a], points[b]
        if pa[1] < 1e-6 and pb[1] < 1e-6:
            continue  # on the floor: no water
        e = pb - pa
        normal_len = np.array([e[1], -e[0]])  # the outward normal times the edge's length
        qa, qb = RHO * G * max(level - pa[1], 0.0), RHO * G * max(level - pb[1], 0.0)
        loads[a] -= normal_len * (qa / 3 + qb / 6)
        loads[b] -= normal_len * (qa / 6 + qb / 3)
    return loads


def tip_equivalent(points, loads, tip, length, n=2000):
    eta = (np.arange(n) + 0.5) * length / n
    s = eta / length
    centre = X_BASE + tip * (3 * s * s - s ** 3) / 2
    moment = np.zeros(n)
    for (x, y), (fx, fy) in zip(points, loads):
        moment += np.where(y > eta, fx * (y - eta) - fy * (x - centre), 0.0)
    return 3.0 / length ** 3 * np.sum(moment * (length - eta)) * (length / n)


def summary(path, t0, t1, tip, length):
    run = Run(path)
    kinds = [k for k in run.snapshots if k.startswith("wall_") or k.startswith("outline_")]
    if len(kinds) != 1:
        sys.exit(f"{path}: expected one structure outline among the snapshots, found {kinds}")
    snaps = [run.snapshot(p) for t, p in run.snapshots[kinds[0]] if t0 <= t <= t1]
    if len(snaps) < 2:
        sys.exit(f"{path}: fewer than two outline snapshots in [{t0}, {t1}] s")
    points = np.mean([s["points"][:, :2] for s in snaps], axis=0)
    loads = np.mean([s["fields"]["pressure_load"][0][:, :2] + s["fields"]["contact_load"][0][:, :2] for s in snaps],
                    axis=0)
    t = run.time
    w = (t >= t0) & (t <= t1)
    levels = [v[w].mean() for k, v in run.series.items() if k.startswith("water_level_")]
    level = float(np.mean(levels))
    if tip is None:
        if "tip_displacement_x" not in run.series:
            sys.exit(f"{path}: a rigid wall: give --tip")
        tip = float(run.series["tip_displacement_x"][w].mean())
    exact = exact_loads(points, level)
    # The window's two halves, for the spread of the mean.
    half = len(snaps) // 2
    halves = [np.mean([s["fields"]["pressure_load"][0][:, :2] + s["fields"]["contact_load"][0][:, :2]
                       for s in part], axis=0) for part in (snaps[:half], snaps[half:])]
    q = tip_equivalent(points, loads, tip, length)
    q_exact = tip_equivalent(points, exact, tip, length)
    qh = [tip_equivalent(points, h, tip, length) for h in halves]
    print(f"{path}: {len(snaps)} snapshots in [{t0}, {t1}] s, level {level * 1e3:.2f} mm, tip {tip * 1e3:.3f} mm")
    print(f"  net force      SPH ({loads[:, 0].sum():+.4f}, {loads[:, 1].sum():+.4f})  "
          f"exact ({exact[:, 0].sum():+.4f}, {exact[:, 1].sum():+.4f}) N/m")
    print(f"  tip-equivalent SPH {q:+.5f} (halves {qh[0]:+.5f}, {qh[1]:+.5f})  exact {q_exact:+.5f}  "
          f"SPH - exact {q - q_exact:+.5f} N/m (positive: away from upright)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--t0", type=float, required=True)
    ap.add_argument("--t1", type=float, required=True)
    ap.add_argument("--tip", type=float, help="the tip deflection of a rigid wall's bent shape (m)")
    ap.add_argument("--length", type=float, default=0.08, help="the cantilever's length (m)")
    a = ap.parse_args()
    for path in a.runs:
        summary(path, a.t0, a.t1, a.tip, a.length)


if __name__ == "__main__":
    main()
