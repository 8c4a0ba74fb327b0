#!/usr/bin/python3
"""Speed against error of the fluid (docs/fluid.md), from fluid_accuracy's run.h5.

    /usr/bin/python3 benchmarks/fluid/plot_fluid_accuracy.py <dir with run.h5> docs/fluid_accuracy.png
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FormatStrFormatter  # noqa: E402


def main():
    src, png = sys.argv[1], sys.argv[2]
    with h5py.File(src + "/run.h5", "r") as f:
        ts = f["timeseries"]
        dx = ts["dx"][:] * 1e3
        # the floor against the water's weight, the frequency by the damped
        # sine's fit (the crossings where an older table lacks them)
        weight = "floor_pressure_error_against_weight" in ts
        ep = abs(ts["floor_pressure_error_against_weight" if weight else "floor_pressure_error"][:])
        fit = "sloshing_frequency_fit_error" in ts
        ef = abs(ts["sloshing_frequency_fit_error" if fit else "sloshing_frequency_error"][:])
        wh = ts["wall_seconds_hydrostatic"][:]
        ws = ts["wall_seconds_sloshing"][:]
        # simulated seconds of each sloshing run (fluid_accuracy's default, 3 s, if not stored)
        t_slosh = ts["sloshing_seconds"][:] if "sloshing_seconds" in ts else 3.0
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].loglog(dx, ep, "o-", label="hydrostatic floor pressure" + (" (the weight)" if weight else " (981 Pa)"))
    ax[0].loglog(dx, ef, "s-", label="first sloshing frequency" + (", fitted (Lamb)" if fit else ", crossings"))
    ax[0].set_xlabel("dx (mm)")
    ax[0].set_ylabel("|error| (%)")
    ax[0].grid(True, which="both", alpha=0.3)
    ax[0].legend()
    ax[1].loglog(wh / 0.6, ep, "o-", label="hydrostatic")
    ax[1].loglog(ws / t_slosh, ef, "s-", label="sloshing")
    for x, y, d in zip(ws / t_slosh, ef, dx):
        ax[1].annotate(f"{d:g} mm", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax[1].set_xlabel("wall seconds per simulated second")
    ax[1].set_ylabel("|error| (%)")
    ax[1].grid(True, which="both", alpha=0.3)
    ax[1].legend()
    # plain numbers on the log axes (minor ticks labelled where a decade holds no major one)
    for axis in (ax[0].xaxis, ax[0].yaxis, ax[1].yaxis):
        axis.set_major_formatter(FormatStrFormatter("%g"))
        axis.set_minor_formatter(FormatStrFormatter("%g"))
    ax[1].xaxis.set_major_formatter(FormatStrFormatter("%g"))
    fig.suptitle("seiche fluid_sph: paper tank, error against dx and cost")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
