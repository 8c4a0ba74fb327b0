#!/usr/bin/python3
"""A run's results in the formats other tools load first: CSV and VTK.

    /usr/bin/python3 tools/export.py RUN [--csv] [--dt S] [--vtk] [--output DIR]

RUN is a run's folder or its run.h5 (docs/output.md). Run with Debian's
interpreter (python3-h5py, python3-meshio); `seiche export` calls it.

--csv writes DIR/timeseries.csv: every time series on a uniform time grid
from the first row to the last, step --dt (default the scene's
output.timeseries_interval, or the median row spacing when that is 0),
linearly interpolated between the run's rows, which are not uniform (the
step size varies). The header row holds `name (units)`; the first column is
`time (s)`.

--vtk writes, for each snapshot kind (particles, plate, ...), one
DIR/<kind>_<k>.vtu per snapshot (points with z = 0, the kind's cells, every
field as point or cell data) and DIR/<kind>.pvd, the series with its times,
which ParaView opens as one time-dependent data set.

DIR defaults to the run's folder. Prints each file written.
"""

import argparse
import csv
import os
import sys
from xml.sax.saxutils import quoteattr

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from seiche_results import Run, RunFileError  # noqa: E402


def timeseries_interval(run):
    """output.timeseries_interval of the run's resolved scene, or None."""
    try:
        import yaml
    except ImportError:
        return None
    scene = yaml.safe_load(run.scene) if run.scene else None
    value = ((scene or {}).get("output") or {}).get("timeseries_interval")
    return float(value) if value else None


def uniform_grid(t, dt):
    """t[0], t[0] + dt, ... up to t[-1]; a last point within rounding of t[-1] is t[-1]."""
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    return np.minimum(t[0] + dt * np.arange(n), t[-1])


def write_csv(run, dt, out_dir):
    t = run.time
    if len(t) < 2:
        raise RunFileError(f"{run.path}: fewer than two time-series rows, nothing to interpolate")
    if dt is None:
        dt = timeseries_interval(run) or float(np.median(np.diff(t)))
    if (t[-1] - t[0]) / dt > 1e7:
        raise RunFileError(f"--dt: {dt} s gives more than 1e7 rows over {t[-1] - t[0]:g} s")
    grid = uniform_grid(t, dt)
    names = sorted(run.series)
    columns = [grid]
    header = ["time (s)"]
    for name in names:
        tt, y = run.get(name)
        columns.append(np.interp(grid, tt, y, left=np.nan, right=np.nan))
        header.append(f"{name} ({run.units[name]})" if run.units[name] else name)
    path = os.path.join(out_dir, "timeseries.csv")
    with open(path, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(header)
        for row in np.column_stack(columns):
            w.writerow([repr(float(v)) for v in row])
    return [path]


MESHIO_CELLS = {"quads": "quad", "vertices": "vertex"}


def write_vtk(run, out_dir):
    import meshio

    written = []
    for kind, entries in sorted(run.snapshots.items()):
        datasets = []
        for k, (time, group) in enumerate(entries):
            snap = run.snapshot(group)
            pts = snap["points"]
            points = np.column_stack([pts[:, :2], np.zeros(len(pts))])
            if snap["cells"] is None:
                cells = [("vertex", np.arange(len(pts)).reshape(-1, 1))]
            else:
                name, conn = snap["cells"]
                conn = np.asarray(conn, dtype=np.int64)
                cells = [(MESHIO_CELLS[name], conn.reshape(len(conn), -1))]
            n_cells = len(cells[0][1])
            point_data, cell_data = {}, {}
            for name, (values, _units) in snap["fields"].items():
                if len(values) == len(pts):
                    point_data[name] = values
                elif len(values) == n_cells:
                    cell_data[name] = [values]
                else:
                    raise SystemExit(f"{run.path}:{group}/{name}: {len(values)} values for "
                                     f"{len(pts)} points and {n_cells} cells")
            file = f"{kind}_{k:06d}.vtu"
            meshio.write(os.path.join(out_dir, file), meshio.Mesh(points, cells, point_data=point_data,
                                                                    cell_data=cell_data))
            datasets.append((time, file))
            written.append(os.path.join(out_dir, file))
        pvd = os.path.join(out_dir, f"{kind}.pvd")
        with open(pvd, "w") as out:
            out.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
            for time, file in datasets:
                out.write(f'    <DataSet timestep="{time!r}" part="0" file={quoteattr(file)}/>\n')
            out.write("  </Collection>\n</VTKFile>\n")
        written.append(pvd)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", help="a run's folder or its run.h5")
    ap.add_argument("--csv", action="store_true", help="the time series on a uniform grid: timeseries.csv")
    ap.add_argument("--dt", type=float, help="the CSV grid's step (s)")
    ap.add_argument("--vtk", action="store_true", help="the snapshots as .vtu files and a .pvd series per kind")
    ap.add_argument("--output", "-o", help="folder for the files (default: the run's folder)")
    a = ap.parse_args(argv)
    if not (a.csv or a.vtk):
        ap.error("give --csv, --vtk or both")
    if a.dt is not None and not a.csv:
        ap.error("--dt is an option of --csv")
    if a.dt is not None and not (a.dt > 0.0 and np.isfinite(a.dt)):
        ap.error(f"--dt: {a.dt} must be a positive number of seconds")
    try:
        run = Run(a.run)
        if a.vtk and not run.snapshots:
            raise RunFileError(f"{run.path}: the run holds no snapshots for --vtk (output.snapshot_interval: 0?)")
        out_dir = a.output or os.path.dirname(os.path.abspath(run.path))
        os.makedirs(out_dir, exist_ok=True)
        written = []
        if a.csv:
            written += write_csv(run, a.dt, out_dir)
        if a.vtk:
            written += write_vtk(run, out_dir)
    except RunFileError as e:  # bad input: nothing or only complete files written
        print(f"export.py: error: {e}", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
