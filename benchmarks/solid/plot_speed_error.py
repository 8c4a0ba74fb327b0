#!/usr/bin/python3
"""Error against wall time of the plate solver, from bench_solid_plate's run.h5.

Usage: /usr/bin/python3 benchmarks/solid/plot_speed_error.py RUN_H5 OUT_PNG
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(src, dst):
    with h5py.File(src, "r") as f:
        ts = f["timeseries"]
        cols = {k: ts[k][()] for k in ts.keys()}
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for deg, marker in ((1, "o"), (2, "s")):
        for dt, color in ((1.6e-5, "C0"), (2.5e-4, "C1"), (1e-3, "C2"), (5e-3, "C3")):
            sel = [i for i in range(len(cols["degree"]))
                   if cols["degree"][i] == deg and abs(cols["dt"][i] - dt) < 1e-12]
            if not sel:
                continue
            w = [cols["cpu_ms_per_step"][i] * cols["steps"][i] / 1e3 for i in sel]
            e = [abs(cols["period_error"][i]) * 100 for i in sel]
            a1.loglog(w, e, marker, color=color, label=f"Q{deg}, dt {dt:g} s")
            for i in sel:
                a1.annotate(f"{int(cols['n_thickness'][i])}x{int(cols['n_height'][i])}",
                            (cols["cpu_ms_per_step"][i] * cols["steps"][i] / 1e3, abs(cols["period_error"][i]) * 100), fontsize=7)
        sel = sorted((i for i in range(len(cols["degree"])) if cols["degree"][i] == deg and abs(cols["dt"][i] - 2.5e-4) < 1e-12), key=lambda i: cols["dofs"][i])
        a2.loglog([cols["dofs"][i] for i in sel], [abs(cols["elastica_error"][i]) * 100 for i in sel],
                  marker + "-", label=f"Q{deg}")
    a1.set_xlabel("CPU time of 0.6 s simulated (s)")
    a1.set_ylabel("|period error| vs beam theory (%)")
    a1.set_title("free vibration, E = 10 MPa plate")
    a1.grid(True, which="both", alpha=0.3)
    a1.legend(fontsize=7)
    a2.set_xlabel("free dofs")
    a2.set_ylabel("|elastica tip error| (%), P L^2/EI = 5")
    a2.set_title("static elastica, L/t = 100")
    a2.grid(True, which="both", alpha=0.3)
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(dst, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
