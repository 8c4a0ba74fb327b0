"""Reading seiche run files (run.h5, the layout of docs/output.md) into numpy.

    import sys; sys.path.insert(0, "SEICHE/tools")
    from seiche_results import Run
    run = Run("out/run.h5")          # or Run("out"), the run's folder
    t, x = run.get("tip_displacement_x"); run.units["tip_displacement_x"]   # 'm'
    run.status, run.results["n_steps"], run.scene      # status text, (value, units), the resolved scene (YAML text)
    for time, path in run.snapshots["particles"]:
        snap = run.snapshot(path)    # {'time', 'points', 'cells', 'fields': {name: (array, units)}}

Needs Debian's python3-h5py (run with /usr/bin/python3). A run that is still
going can be read up to its last flush: the writer takes no lock on run.h5 and
this reader asks for none. Used by tools/plot.py, tools/export.py and
benchmarks/paper/paper_table.py, so the peak rule below is written once.
"""

import os

import h5py
import numpy as np


def text(value):
    """HDF5 string attributes come back as bytes or str depending on how they were written."""
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.shape == ():
        return text(value[()])
    return str(value)


def run_file(path):
    """run.h5 itself, or the run.h5 in a run's folder."""
    return os.path.join(path, "run.h5") if os.path.isdir(path) else path


def open_run(path):
    """The HDF5 file of a run, read-only and without a lock (a running run can be read)."""
    try:
        return h5py.File(run_file(path), "r", locking=False)
    except TypeError:  # h5py older than 3.5 has no locking argument
        return h5py.File(run_file(path), "r")


class RunFileError(Exception):
    """A path that is not a readable seiche run: the tools exit 2 on it."""


class Run:
    """The time series, meta data and snapshot index of one run.h5."""

    def __init__(self, path, label=None):
        self.path = run_file(path)
        if not os.path.exists(path):
            raise RunFileError(f"{path}: no such file or folder")
        if not os.path.isfile(self.path):
            raise RunFileError(f"{self.path}: no such file")
        if not h5py.is_hdf5(self.path):
            raise RunFileError(f"{self.path}: not an HDF5 file (a seiche run.h5 or its folder is expected)")
        self.series = {}
        self.units = {}
        self.snapshots = {}  # kind -> list of (time, group path), by time
        with open_run(self.path) as f:
            meta = f["/meta"].attrs if "/meta" in f else {}
            self.status = text(meta["status"]) if "status" in meta else "unknown"
            self.scene = text(meta["scene"]) if "scene" in meta else ""
            self.scene_name = self._scene_name(self.scene)
            self.results = {}  # /meta/<result> scalar datasets: name -> (value, units)
            if "/meta" in f:
                for name, ds in f["/meta"].items():
                    if isinstance(ds, h5py.Dataset) and ds.shape == ():
                        self.results[name] = (float(ds[()]), text(ds.attrs.get("units", "")))
            if "/timeseries/time" not in f:
                raise RunFileError(f"{self.path}: no /timeseries/time dataset (not a seiche run file?)")
            ts = f["/timeseries"]
            # The rows every series holds (a run killed inside a flush may
            # leave some series longer; files without the attribute: all).
            rows = int(ts.attrs["rows"]) if "rows" in ts.attrs else None
            self.time = ts["time"][:rows]
            for name, ds in ts.items():
                if name == "time" or not isinstance(ds, h5py.Dataset) or ds.ndim != 1:
                    continue
                values = ds[:]
                n = min(len(values), len(self.time))
                self.series[name] = values[:n]
                self.units[name] = text(ds.attrs["units"]) if "units" in ds.attrs else ""
            if "/fields" in f:
                for kind, group in f["/fields"].items():
                    entries = []
                    for key, snap in group.items():
                        if isinstance(snap, h5py.Group) and "time" in snap.attrs:
                            entries.append((float(snap.attrs["time"]), f"/fields/{kind}/{key}"))
                    if entries:
                        self.snapshots[kind] = sorted(entries)
        self.label = label or self.scene_name or self._folder_label(self.path)

    @staticmethod
    def _scene_name(scene_yaml):
        for line in scene_yaml.splitlines():
            if line.startswith("name:"):
                return line.split(":", 1)[1].strip().strip("'\"") or None
        return None

    @staticmethod
    def _folder_label(path):
        folder = os.path.basename(os.path.dirname(os.path.abspath(path)))
        base = os.path.splitext(os.path.basename(path))[0]
        return folder if base == "run" and folder else base

    def get(self, name):
        """(time, values) of a series, or None when the run did not write it."""
        if name not in self.series:
            return None
        values = self.series[name]
        return self.time[: len(values)], values

    def snapshot(self, path):
        """One snapshot group: its time, points (n x 2), cells ('quads' n x 4 or
        'vertices' n) as (kind, array), and every other dataset as (array, units)."""
        with open_run(self.path) as f:
            g = f[path]
            out = {"time": float(g.attrs["time"]), "points": g["points"][:], "cells": None, "fields": {}}
            for name, ds in g.items():
                if name == "points" or not isinstance(ds, h5py.Dataset):
                    continue
                if name in ("quads", "vertices"):
                    out["cells"] = (name, ds[:])
                else:
                    out["fields"][name] = (ds[:], text(ds.attrs.get("units", "")))
        return out


def local_maxima(t, y, n, min_fraction=0.1):
    """Times of the first n local maxima of y whose prominence over the
    surrounding minima is at least min_fraction of max(y) (ripple ignored)."""
    if len(y) < 3 or np.max(y) <= 0.0:
        return []
    threshold = min_fraction * np.max(y)
    times = []
    i_min = 0
    candidate = None
    for i in range(1, len(y) - 1):
        if candidate is None:
            if y[i] - y[i_min] >= threshold and y[i] >= y[i - 1] and y[i] > y[i + 1]:
                candidate = i
            elif y[i] < y[i_min]:
                i_min = i
        else:
            if y[i] > y[candidate]:
                candidate = i
            elif y[candidate] - y[i] >= threshold:  # came down far enough: a real peak
                times.append(float(t[candidate]))
                if len(times) == n:
                    break
                candidate, i_min = None, i
    return times
