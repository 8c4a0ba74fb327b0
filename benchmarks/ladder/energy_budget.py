#!/usr/bin/python3
"""The water's energy budget of a run with fluid.energy_terms: true.

    /usr/bin/python3 benchmarks/ladder/energy_budget.py RUN [--t0 1] [--t1 4]
        [--map OUT.png --near 0.15,0.08]

Prints, over [t0, t1], the change of the water's mechanical energy (kinetic,
potential, internal), the work of each term on the water (the ghosts, the
artificial viscosity and the density diffusion between particles, the tank's
images, the no-tension surface hold, the pressure's time lag, the contact)
and what the sum leaves unexplained; beside it the wall's work through its
loads. With --map: where the pairs dissipated over the window, from the
particle snapshots nearest t0 and t1 (`dissipated_energy`, by particle id),
drawn at the particles' positions at t1, with the share within 1 and 3 cm
of the point --near (x, y in m). docs/fluid.md, "The energy budget".
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seiche_results import Run  # noqa: E402

TERMS = [
    "work_ghosts_kinetic_fluid", "work_ghosts_internal_fluid", "work_viscosity_fluid",
    "work_density_diffusion_fluid", "work_images_kinetic_fluid", "work_images_internal_fluid",
    "work_surface_hold_fluid", "work_pressure_lag_fluid", "work_contact_fluid", "work_table_fluid",
    "work_shifting_fluid", "work_xsph_fluid",
]


def change(run, name, t0, t1):
    """The series' change over [t0, t1], None when the run did not write it."""
    got = run.get(name)
    if got is None:
        return None
    t, y = got
    return np.interp(t1, t, y) - np.interp(t0, t, y)


def budget(run, t0, t1):
    total = change(run, "mechanical_energy_fluid", t0, t1)
    parts = " ".join(f"{n.split('_')[0]} {change(run, n + '_energy_fluid', t0, t1) or 0.0:+.3e}"
                     for n in ("kinetic", "potential", "internal"))
    print(f"[{t0:g}, {t1:g}] s: the water's mechanical energy changes by {total:+.4e} J/m ({parts})")
    s = 0.0
    for n in TERMS:
        w = change(run, n, t0, t1)
        if w is None:
            print(f"  {n:32s} (not written)")
            continue
        s += w
        print(f"  {n:32s} {w:+.4e} J/m")
    print(f"  {'sum of the terms':32s} {s:+.4e} J/m; unexplained {total - s:+.4e} J/m")
    print(f"  the walls' work on the water (-work_pressure_structures) {-(change(run, 'work_pressure_structures', t0, t1) or 0.0):+.4e} J/m")


def nearest_snapshot(run, t):
    snaps = run.snapshots.get("particles")
    if not snaps:
        sys.exit(f"{run.path}: --map needs particle snapshots with dissipated_energy "
                 "(run with --set output.snapshot_interval=T --set fluid.energy_terms=true)")
    return min(snaps, key=lambda s: abs(s[0] - t))


def by_id(snap, name):
    ids = snap["fields"]["id"][0].astype(int)
    v = snap["fields"][name][0] if name != "points" else snap["points"]
    out = np.empty_like(v)
    out[ids] = v
    return out


def dissipation_map(run, t0, t1, near, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    (ta, pa), (tb, pb) = nearest_snapshot(run, t0), nearest_snapshot(run, t1)
    a, b = run.snapshot(pa), run.snapshot(pb)
    if "dissipated_energy" not in b["fields"]:
        sys.exit(f"{run.path}: its snapshots have no dissipated_energy (run with --set fluid.energy_terms=true)")
    e = by_id(b, "dissipated_energy") - by_id(a, "dissipated_energy")
    p = by_id(b, "points")
    d = np.hypot(p[:, 0] - near[0], p[:, 1] - near[1])
    print(f"dissipated by the pairs over [{ta:.3f}, {tb:.3f}] s: {e.sum():.4e} J/m")
    for r in (0.01, 0.03):
        sel = d < r
        print(f"  within {100 * r:.0f} cm of ({near[0]:g}, {near[1]:g}): {e[sel].sum():.4e} J/m "
              f"({100 * e[sel].sum() / e.sum():.0f} %, {sel.sum()} of {len(e)} particles)")
    if "fluid_mass" not in run.results:
        sys.exit(f"{run.path}: no /meta/fluid_mass (the run has not finished)")
    area = run.results["fluid_mass"][0] / 1000.0 / len(e)  # a particle's, at rho0 = 1000 kg/m^3
    fig, ax = plt.subplots(figsize=(10, 4))
    per_area = e / area
    sc = ax.scatter(p[:, 0], p[:, 1], c=per_area, s=3, cmap="inferno", vmin=0.0,
                    vmax=np.percentile(per_area, 99.5))
    fig.colorbar(sc, label="dissipated over the window per area (J/m^3)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"where the pairs dissipate, [{ta:.2f}, {tb:.2f}] s")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--t0", type=float, default=1.0)
    ap.add_argument("--t1", type=float, default=4.0)
    ap.add_argument("--map")
    ap.add_argument("--near", default="0.15,0.08")
    args = ap.parse_args()
    run = Run(args.run)
    if args.t1 > run.time[-1] + 1e-9:
        sys.exit(f"{run.path}: --t1 {args.t1:g} s is past the last row ({run.time[-1]:g} s)")
    budget(run, args.t0, args.t1)
    if args.map:
        dissipation_map(run, args.t0, args.t1, [float(v) for v in args.near.split(",")], args.map)


if __name__ == "__main__":
    main()
