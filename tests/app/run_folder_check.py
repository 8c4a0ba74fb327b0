#!/usr/bin/python3
"""Checks of a run folder for the app tests, with Debian's python3-h5py and
python3-meshio. Exit 0 and one line per check; exit 1 with the first problem.

    /usr/bin/python3 tests/app/run_folder_check.py sidecars RUN_DIR
        every XDMF sidecar, read with meshio, gives exactly run.h5's points,
        cells and arrays at every snapshot; a structure outline's nodal loads
        sum to its force series
    /usr/bin/python3 tests/app/run_folder_check.py killed RUN_DIR
        a run killed (SIGKILL) while it wrote: run.h5 opens, /meta/status is
        still `running`, every series holds at least the rows /timeseries'
        `rows` attribute counts and the times increase over them, every
        sidecar is whole XML whose every DataItem names a dataset run.h5
        holds with the stated dimensions, and meshio reads it
    /usr/bin/python3 tests/app/run_folder_check.py export RUN_DIR EXPORT_DIR DT
        `seiche export --csv --dt DT --vtk` output: timeseries.csv holds every
        series of run.h5 under `name (units)` on a uniform grid of step DT,
        equal to run.h5's rows interpolated there; each kind's .pvd lists every
        snapshot at its time, and each .vtu, read with meshio, gives exactly
        run.h5's points, cells and arrays
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import meshio
import numpy as np


def fail(msg):
    print("run_folder_check: " + msg, file=sys.stderr)
    sys.exit(1)


def check_sidecars(run):
    sidecars = sorted(glob.glob(os.path.join(run, "*.xdmf")))
    if not sidecars:
        fail(f"no .xdmf in {run}")
    with h5py.File(os.path.join(run, "run.h5"), "r") as h5:
        for path in sidecars:
            name = os.path.basename(path)[: -len(".xdmf")]
            groups = sorted(h5["fields/" + name].keys())
            with meshio.xdmf.TimeSeriesReader(path) as reader:
                points, cells = reader.read_points_cells()
                g0 = h5[f"fields/{name}/{groups[0]}"]
                if not np.array_equal(points[:, :2], g0["points"][()]):
                    fail(f"{name}: the first snapshot's points differ from run.h5")
                kind = "quad" if "quads" in g0 else "vertex"
                blocks = [c for c in cells if c.type == kind]
                if len(blocks) != 1:
                    fail(f"{name}: meshio reads cells {[c.type for c in cells]}, expected one {kind} block")
                expected = g0["quads"][()] if kind == "quad" else np.arange(len(points)).reshape(-1, 1)
                if not np.array_equal(np.reshape(blocks[0].data, expected.shape), expected):
                    fail(f"{name}: the {kind} cells differ from run.h5")
                if reader.num_steps != len(groups):
                    fail(f"{name}: meshio sees {reader.num_steps} steps, run.h5 holds {len(groups)}")
                n_arrays = 0
                for k in range(reader.num_steps):
                    t, point_data, cell_data = reader.read_data(k)
                    g = h5[f"fields/{name}/{groups[k]}"]
                    if abs(t - g.attrs["time"]) > 1e-12 * max(1.0, abs(t)):
                        fail(f"{name}: step {k} at t = {t}, run.h5 says {g.attrs['time']}")
                    arrays = {**point_data, **{key: v[0] for key, v in cell_data.items()}}
                    stored = [key for key in g.keys() if key not in ("points", "quads", "vertices")]
                    if sorted(arrays) != sorted(stored):
                        fail(f"{name}: step {k}: meshio reads {sorted(arrays)}, run.h5 holds {sorted(stored)}")
                    for key in stored:
                        a = np.asarray(arrays[key]).reshape(g[key].shape)
                        if not np.array_equal(a, g[key][()]):
                            fail(f"{name}: step {k}: '{key}' differs from run.h5")
                        n_arrays += 1
            print(f"{name}.xdmf: {reader.num_steps} steps, {len(points)} points, {len(blocks[0].data)} {kind} cells, "
                  f"{n_arrays} arrays equal to run.h5")
            if "pressure_load" in g0:
                check_outline_loads(h5, name, groups)


def check_outline_loads(h5, name, groups):
    """A structure outline's nodal loads sum to its pressure_force_* and
    contact_force_* rows at the snapshots' times (where a row was written)."""
    structures = [n for n in h5["fields"] if "pressure_load" in next(iter(h5["fields/" + n].values()))]
    if len(structures) != 1:  # which is the first (no suffix) is not stored
        print(f"{name}: the nodal loads not checked ({len(structures)} structures)")
        return
    suffix = ""
    times = h5["timeseries/time"][()]
    n_checked = 0
    for key in groups:
        g = h5[f"fields/{name}/{key}"]
        rows = np.nonzero(np.abs(times - g.attrs["time"]) <= 1e-12 * max(1.0, abs(g.attrs["time"])))[0]
        if len(rows) == 0:
            continue
        for field, series in (("pressure_load", "pressure_force"), ("contact_load", "contact_force")):
            total = g[field][()].sum(axis=0)
            for c, axis in enumerate("xy"):
                row = h5[f"timeseries/{series}_{axis}{suffix}"][rows[0]]
                if abs(total[c] - row) > 1e-9 * max(1.0, abs(row)):
                    fail(f"{name}/{key}: '{field}' sums to {total[c]} in {axis}, {series}_{axis}{suffix} is {row}")
        n_checked += 1
    if n_checked == 0:
        fail(f"{name}: no snapshot at the time of a time-series row")
    print(f"{name}: the nodal loads sum to the force series at {n_checked} snapshots")


def check_killed(run):
    with h5py.File(os.path.join(run, "run.h5"), "r") as h5:
        status = h5["meta"].attrs["status"]
        status = status.decode() if isinstance(status, bytes) else status
        if status != "running":
            fail(f"status '{status}', expected 'running'")
        ts = h5["timeseries"]
        if "rows" not in ts.attrs:
            fail("/timeseries has no 'rows' attribute")
        rows = int(ts.attrs["rows"])
        if rows == 0:
            fail("no rows")
        for name in ts:  # a kill inside a flush may leave some longer, none shorter
            if ts[name].shape[0] < rows:
                fail(f"/timeseries/{name} has {ts[name].shape[0]} rows, /timeseries says {rows}")
        t = ts["time"][:rows]
        if np.any(np.diff(t) <= 0):
            fail("the times do not increase")
        n_items = 0
        sidecars = sorted(glob.glob(os.path.join(run, "*.xdmf")))
        for path in sidecars:
            try:
                root = ET.parse(path).getroot()
            except ET.ParseError as e:
                fail(f"{os.path.basename(path)} is not whole XML: {e}")
            for item in root.iter("DataItem"):
                ref = item.text.strip()
                if not ref.startswith("run.h5:"):
                    fail(f"{os.path.basename(path)}: DataItem '{ref}' is not in run.h5")
                dset = ref[len("run.h5:"):]
                if dset not in h5:
                    fail(f"{os.path.basename(path)} lists {dset}, which run.h5 does not hold")
                dims = tuple(int(d) for d in item.get("Dimensions").split())
                shape = h5[dset].shape
                if shape != dims and not (len(dims) == 1 and shape == (dims[0], 1)):
                    fail(f"{dset}: {shape} in run.h5, {dims} in {os.path.basename(path)}")
                h5[dset][()]
                n_items += 1
            with meshio.xdmf.TimeSeriesReader(path) as reader:
                reader.read_points_cells()
                for k in range(reader.num_steps):
                    reader.read_data(k)
    print(f"killed run: {len(t)} rows to t = {t[-1]:.4f} s, {len(sidecars)} sidecars, {n_items} data items, all readable")


def check_export(run, exported, dt):
    dt = float(dt)
    with h5py.File(os.path.join(run, "run.h5"), "r") as h5:
        ts = h5["timeseries"]
        t = ts["time"][()]
        with open(os.path.join(exported, "timeseries.csv")) as f:
            header = f.readline().rstrip("\n").split(",")
        table = np.loadtxt(os.path.join(exported, "timeseries.csv"), delimiter=",", skiprows=1, ndmin=2)
        if header[0] != "time (s)":
            fail(f"timeseries.csv: first column '{header[0]}'")
        grid = table[:, 0]
        if abs(grid[0] - t[0]) > 1e-15 or np.max(np.abs(np.diff(grid) - dt)) > 1e-12 or grid[-1] > t[-1] + 1e-12 \
                or t[-1] - grid[-1] >= dt:
            fail(f"timeseries.csv: the grid {grid[0]} .. {grid[-1]} s is not uniform at {dt} s over {t[0]} .. {t[-1]} s")
        names = sorted(n for n in ts if n != "time")
        units = [ts[n].attrs["units"] for n in names]
        units = [u.decode() if isinstance(u, bytes) else str(u) for u in units]
        expected = ["time (s)"] + [f"{n} ({u})" if u else n for n, u in zip(names, units)]
        if header != expected:
            fail(f"timeseries.csv: header {header[:4]}..., expected {expected[:4]}...")
        for k, n in enumerate(names):
            if not np.allclose(table[:, k + 1], np.interp(grid, t, ts[n][()]), rtol=1e-14, atol=0.0):
                fail(f"timeseries.csv: '{n}' is not run.h5's series interpolated on the grid")
        print(f"timeseries.csv: {len(grid)} rows at {dt} s, {len(names)} series equal to run.h5")
        for kind in sorted(h5["fields"]):
            groups = sorted(h5["fields/" + kind].keys())
            root = ET.parse(os.path.join(exported, kind + ".pvd")).getroot()
            sets = list(root.iter("DataSet"))
            if len(sets) != len(groups):
                fail(f"{kind}.pvd lists {len(sets)} data sets, run.h5 holds {len(groups)} snapshots")
            n_arrays = 0
            for ds, key in zip(sets, groups):
                g = h5[f"fields/{kind}/{key}"]
                if float(ds.get("timestep")) != float(g.attrs["time"]):
                    fail(f"{kind}.pvd: {ds.get('file')} at {ds.get('timestep')}, run.h5 says {g.attrs['time']}")
                mesh = meshio.read(os.path.join(exported, ds.get("file")))
                if not np.array_equal(mesh.points[:, :2], g["points"][()]) or np.any(mesh.points[:, 2] != 0.0):
                    fail(f"{ds.get('file')}: the points differ from run.h5")
                kind_cells = "quad" if "quads" in g else "vertex"
                expected_cells = g["quads"][()] if "quads" in g else np.arange(len(mesh.points)).reshape(-1, 1)
                if len(mesh.cells) != 1 or mesh.cells[0].type != kind_cells or \
                        not np.array_equal(mesh.cells[0].data, expected_cells):
                    fail(f"{ds.get('file')}: cells {[c.type for c in mesh.cells]} differ from run.h5")
                arrays = {**mesh.point_data, **{k: v[0] for k, v in mesh.cell_data.items()}}
                stored = [k for k in g.keys() if k not in ("points", "quads", "vertices")]
                if sorted(arrays) != sorted(stored):
                    fail(f"{ds.get('file')}: arrays {sorted(arrays)}, run.h5 holds {sorted(stored)}")
                for k in stored:
                    if not np.array_equal(np.asarray(arrays[k]).reshape(g[k].shape), g[k][()]):
                        fail(f"{ds.get('file')}: '{k}' differs from run.h5")
                    n_arrays += 1
            print(f"{kind}.pvd: {len(sets)} snapshots, {n_arrays} arrays equal to run.h5")


if __name__ == "__main__":
    checks = {"sidecars": (check_sidecars, 1), "killed": (check_killed, 1), "export": (check_export, 3)}
    if len(sys.argv) < 3 or sys.argv[1] not in checks or len(sys.argv) != 2 + checks[sys.argv[1]][1]:
        fail("usage: run_folder_check.py sidecars|killed RUN_DIR | export RUN_DIR EXPORT_DIR DT")
    checks[sys.argv[1]][0](*sys.argv[2:])
