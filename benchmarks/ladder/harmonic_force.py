#!/usr/bin/python3
"""The water's force on a rigid wall driven as A (sin(2 pi f t + phi) - sin phi),
or its moment about the pivot of a wall rocked as Theta (sin(...) - sin phi)
(--moment): the component in phase with the displacement and in quadrature,
from run files.

    /usr/bin/python3 benchmarks/ladder/harmonic_force.py RUN.h5 --frequency F --amplitude A
        [--phase-deg PHI] [--t0 1.0] [--t1 END] [--suffix ""] [--linear MODES.h5 --wall NAME]
        [--windows DT] [--moment] [--plot OUT.png --labels A,B,...]

Least squares of F(t) = pressure_force_x + contact_force_x on
[c0 + c1 t + a sin(w t + phi) + b cos(w t + phi)] over whole cycles in
[t0, t1], phi the wall's `motion.phase_deg` (default 0; -90 starts the wall
at rest, d = A (1 - cos w t)). Prints a (in phase with the oscillating
displacement A sin(w t + phi), N/m), b (in phase with the velocity), the in-phase force per unit displacement a / A (N/m per m) and the
added mass a / (A w^2) (kg/m), and the work the wall does on the water per
cycle: pi A (-b) from the fit, and from the run's energy series (minus the
change of `work_pressure_structures` over the window, every step's force
times its displacement, so no sampling of the force's noise enters).
With --linear, the same fit of linear theory's force on the wall from rest
(`seiche modes SCENE --forced T:DT --output LIN`, /forced/force_x_<wall>)
over the same window: the reference a run from rest should meet.
With --windows DT (and --linear), the work on the water per cycle in each
window [k DT, (k + 1) DT] from t = 0 to the run's end, the run's (energy
series) beside linear theory's (its force times the wall's velocity
A w cos(w t + phi)): a start's slow transient (a sloshing mode beating with the
motion) moves the work from window to window, and the two can be compared
window by window.
With --moment, the same for a wall rocking about its pivot (`motion.rotation_deg`,
`motion.pivot`): the moment M(t) = pressure_moment + contact_moment about the
pivot (N m/m) against linear theory's /forced/moment_<wall>, --amplitude the
rotation's amplitude in radians, and the added moment of inertia a / (Theta
w^2) (kg m^2/m) in place of the added mass.
Several run files are fitted one after another; with --plot, each run's load
over the window's last three cycles is drawn beside linear theory's from rest.
"""
import argparse
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seiche_results import Run  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="+")
    ap.add_argument("--frequency", type=float, required=True)
    ap.add_argument("--amplitude", type=float, required=True)
    ap.add_argument("--phase-deg", type=float, default=0.0, help="the wall's motion.phase_deg (default 0)")
    ap.add_argument("--t0", type=float, default=1.0)
    ap.add_argument("--t1", type=float, default=None)
    ap.add_argument("--suffix", default="")
    ap.add_argument("--linear", help="modes.h5 of `seiche modes --forced` on the run's scene")
    ap.add_argument("--wall", default="plate", help="the rigid wall's name in --linear (default: plate)")
    ap.add_argument("--windows", type=float, help="with --linear: the work per cycle in windows of DT s from t = 0")
    ap.add_argument("--plot", help="PNG: each run's load and linear theory's over the last three cycles")
    ap.add_argument("--labels", help="comma-separated legend labels for the runs (default: the file names)")
    ap.add_argument("--moment", action="store_true",
                    help="the moment about the wall's pivot; --amplitude is the rotation in rad")
    a = ap.parse_args()
    if a.windows is not None and (a.windows <= 0 or not a.linear):
        ap.error("--windows takes a positive DT and needs --linear")
    labels = a.labels.split(",") if a.labels else a.files
    if len(labels) != len(a.files):
        ap.error("--labels needs one label per run file")
    curves = []
    for path in a.files:
        curves.append(one_run(a, path))
    if a.plot:
        plot(a, curves, labels)


def one_run(a, path):
    run = Run(path)
    t = run.time
    load = "moment" if a.moment else "force_x"
    F = run.series["pressure_" + load + a.suffix] + run.series["contact_" + load + a.suffix]
    unit, per, inertia = ("N m/m", "N m/m per rad", "added moment of inertia") if a.moment else ("N/m", "N/m per m", "added mass")
    inertia_unit = "kg m^2/m" if a.moment else "kg/m"
    work = run.series.get("work_pressure_structures")
    w = 2 * np.pi * a.frequency
    phi = np.radians(a.phase_deg)
    t1 = a.t1 if a.t1 is not None else t[-1]
    n_cycles = np.floor((t1 - a.t0) * a.frequency + 1e-9)
    t1 = a.t0 + n_cycles / a.frequency

    def fit(t, F):
        m = (t >= a.t0 - 1e-9) & (t <= t1 + 1e-9)
        X = np.column_stack([np.ones(m.sum()), t[m], np.sin(w * t[m] + phi), np.cos(w * t[m] + phi)])
        c, *_ = np.linalg.lstsq(X, F[m], rcond=None)
        return c, (F[m] - X @ c).std()

    def report(label, c, resid, per_cycle_energy=None):
        amp = f"Theta = {a.amplitude} rad" if a.moment else f"A = {a.amplitude} m"
        print(f"{label}: f = {a.frequency} Hz, {amp}, phase {a.phase_deg:g} deg, {int(n_cycles)} cycles in [{a.t0}, {t1:.3f}] s")
        print(f"  in phase with displacement {c[2]:.6g} {unit}, with velocity {c[3]:.6g} {unit}, residual RMS {resid:.4g} {unit}")
        print(f"  load per unit displacement {c[2] / a.amplitude:.5g} {per}, {inertia} {c[2] / (a.amplitude * w * w):.5g} {inertia_unit}")
        line = f"  work on the water per cycle: {-np.pi * a.amplitude * c[3]:.3e} J/m from the fit"
        if per_cycle_energy is not None:
            line += f", {per_cycle_energy:.3e} J/m from the energy series"
        print(line)

    c, resid = fit(t, F)
    energy = None
    if work is not None:
        i0, i1 = np.searchsorted(t, a.t0), min(np.searchsorted(t, t1), len(t) - 1)
        energy = -(work[i1] - work[i0]) / ((t[i1] - t[i0]) * a.frequency)
    report(path, c, resid, energy)
    if a.linear:
        with h5py.File(a.linear, "r") as f:
            name = f"forced/{'moment' if a.moment else 'force_x'}_" + a.wall
            if name not in f:
                raise SystemExit(f"{a.linear}: no /{name} (run `seiche modes SCENE --forced T:DT --output DIR`)")
            tl, Fl = f["forced/time"][()], f[name][()]
        cl, rl = fit(tl, Fl)
        report(f"linear theory from rest ({a.linear})", cl, rl)
        print(f"  run against linear from rest: in phase {100 * (c[2] / cl[2] - 1):+.1f} %")
        if a.windows and work is None:
            print("  --windows: the run has no work_pressure_structures series")
        elif a.windows:
            power = -Fl * a.amplitude * w * np.cos(w * tl + phi)  # the wall's power into the water
            wl = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(tl))])
            cycles = a.windows * a.frequency
            n_windows = int(np.floor(min(t[-1], tl[-1]) / a.windows + 1e-9))
            print("  work on the water per cycle by window (J/m): run, linear theory, run - linear")
            for lo, hi in ((k * a.windows, (k + 1) * a.windows) for k in range(n_windows)):
                run_w = -(np.interp(hi, t, work) - np.interp(lo, t, work)) / cycles
                lin_w = (np.interp(hi, tl, wl) - np.interp(lo, tl, wl)) / cycles
                print(f"    [{lo:g}, {hi:g}] s  {run_w:+.3e}  {lin_w:+.3e}  {run_w - lin_w:+.3e}")
    m = (t >= t1 - 3 / a.frequency - 1e-9) & (t <= t1 + 1e-9)
    curve = {"t": t[m], "F": F[m], "unit": unit, "load": load}
    if a.linear:
        ml = (tl >= t1 - 3 / a.frequency - 1e-9) & (tl <= t1 + 1e-9)
        curve["tl"], curve["Fl"] = tl[ml], Fl[ml]
    return curve


def plot(a, curves, labels):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4))
    for c, lab in zip(curves, labels):
        ax.plot(c["t"], c["F"], lw=0.7, label=lab)
    if "tl" in curves[0]:
        ax.plot(curves[0]["tl"], curves[0]["Fl"], "k--", lw=1.5, label="linear theory from rest (incompressible)")
    name = "moment about the pivot" if a.moment else "force along x"
    ax.set_xlabel("t (s)")
    ax.set_ylabel(f"the water's {name} ({curves[0]['unit']})")
    ax.set_title(f"the water's load on the wall, {a.frequency:g} Hz")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.plot, dpi=110)
    print(f"wrote {a.plot}")


if __name__ == "__main__":
    main()
