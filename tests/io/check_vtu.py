#!/usr/bin/env python3
"""Independent check of rheo's ParaView output with another reader (meshio).

Usage: check_vtu.py DIR

DIR holds what the test OutputPythonCheck.WritesSeries wrote (one DIR per
encoding: Float64 or Float32, raw or zlib): series.pvd, the
frames it lists, frames.csv (index,time,file) and, per frame, the expected
values computed in C++ from the state: frame_NNNNNN_points.csv and
frame_NNNNNN_cells.csv. The .pvd is parsed with xml.etree, each .vtu with
meshio, and every number is compared. Exit status: 0 = all equal,
1 = a mismatch (each one printed as "MISMATCH ..."), 2 = unreadable input.
"""

import csv
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

try:
    import meshio
except ImportError as exc:  # the check must not pass without its reader
    print(f"check_vtu: cannot import meshio ({exc}); install python3-meshio", file=sys.stderr)
    sys.exit(2)


class Checker:
    def __init__(self):
        self.failures = 0

    def fail(self, where, what):
        self.failures += 1
        print(f"MISMATCH {where}: {what}")

    def equal(self, where, name, got, want):
        """Bit-exact comparison: the C++ side computed both from the same doubles.
        A Float32 array is compared with the doubles rounded to float32 (as
        the writer casts them)."""
        got = np.asarray(got)
        want = np.asarray(want)
        if got.dtype == np.float32:
            want = want.astype(np.float32)
        if got.shape != want.shape:
            self.fail(where, f"{name} shape {got.shape} != expected {want.shape}")
        elif not np.array_equal(got, want):
            bad = tuple(int(i) for i in np.argwhere(got != want)[0])
            index = ", ".join(str(i) for i in bad)
            self.fail(where, f"{name}[{index}] = {float(got[bad])!r}, expected {float(want[bad])!r}")

    def close(self, where, name, got, want, tol, scale=1.0):
        """|got - want| <= tol; for Float32 data <= 1e-6 * scale (the
        rounding of values of magnitude up to `scale` in the file)."""
        if np.asarray(got).dtype == np.float32:
            tol = max(tol, 1e-6 * scale)
        got = np.asarray(got, dtype=np.float64)
        want = np.asarray(want, dtype=np.float64)
        if got.shape != want.shape:
            self.fail(where, f"{name} shape {got.shape} != expected {want.shape}")
        elif not np.allclose(got, want, rtol=0.0, atol=tol):
            err = np.max(np.abs(got - want))
            self.fail(where, f"{name} differs by {err:.3g} (> {tol:g})")


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    return rows


def column(rows, *names, dtype=np.float64):
    return np.array([[float(r[n]) for n in names] for r in rows], dtype=dtype).squeeze(axis=1 if len(names) == 1 else None)


def check_frame(chk, directory, file_name):
    where = file_name
    stem = file_name[: -len(".vtu")]
    pts = read_csv(directory / f"{stem}_points.csv")
    cells = read_csv(directory / f"{stem}_cells.csv")
    mesh = meshio.read(directory / file_name)

    # Counts and topology.
    chk.equal(where, "number of points", len(mesh.points), len(pts))
    if len(mesh.cells) != 1 or mesh.cells[0].type != "line":
        chk.fail(where, f"cell blocks {[c.type for c in mesh.cells]}, expected one block of 'line'")
        return
    chk.equal(where, "number of cells", len(mesh.cells[0].data), len(cells))
    chk.equal(where, "connectivity", mesh.cells[0].data.astype(np.int64),
              column(cells, "a", "b").astype(np.int64))

    # Point data.
    x = column(pts, "x", "y", "z")
    scale = max(1.0, float(np.max(np.abs(x))))
    rest = column(pts, "rx", "ry", "rz")
    chk.equal(where, "points", mesh.points, x)
    for name, cols in (("displacement", ("dx", "dy", "dz")), ("velocity", ("vx", "vy", "vz"))):
        if name not in mesh.point_data:
            chk.fail(where, f"point data '{name}' missing")
            continue
        chk.equal(where, name, mesh.point_data[name], column(pts, *cols))
    if "fixed" in mesh.point_data:
        chk.equal(where, "fixed", mesh.point_data["fixed"].astype(np.int64),
                  column(pts, "fixed").astype(np.int64))
    else:
        chk.fail(where, "point data 'fixed' missing")
    # Recomputed here from the file's own points: displacement = x - rest.
    if "displacement" in mesh.point_data:
        chk.close(where, "displacement vs points - rest", mesh.point_data["displacement"],
                  mesh.points - rest, 1e-15, scale)

    # Cell data.
    for name in ("voigt_extension", "damper_extension"):
        if name not in mesh.cell_data:
            chk.fail(where, f"cell data '{name}' missing")
            continue
        chk.equal(where, name, mesh.cell_data[name][0], column(cells, name))
    # Recomputed: voigt = l_v - L, damper = |x_b - x_a| - l_v.
    ab = column(cells, "a", "b").astype(np.int64)
    lv = column(cells, "lv")
    length = np.sqrt(np.sum((mesh.points[ab[:, 1]].astype(np.float64) - mesh.points[ab[:, 0]]) ** 2, axis=1))
    if "voigt_extension" in mesh.cell_data:
        chk.close(where, "voigt_extension vs lv - L", mesh.cell_data["voigt_extension"][0],
                  lv - column(cells, "rest_length"), 1e-15, scale)
    if "damper_extension" in mesh.cell_data:
        chk.close(where, "damper_extension vs l - lv", mesh.cell_data["damper_extension"][0],
                  length - lv, 1e-14, scale)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    directory = Path(argv[1])
    chk = Checker()
    try:
        expected = read_csv(directory / "frames.csv")
        root = ET.parse(directory / "series.pvd").getroot()
        if root.get("type") != "Collection":
            chk.fail("series.pvd", f"VTKFile type {root.get('type')!r}, expected 'Collection'")
        datasets = root.findall("./Collection/DataSet")
        chk.equal("series.pvd", "number of frames", len(datasets), len(expected))
        for ds, want in zip(datasets, expected):
            if ds.get("file") != want["file"]:
                chk.fail("series.pvd", f"file {ds.get('file')!r}, expected {want['file']!r}")
                continue
            chk.equal("series.pvd", f"timestep of {want['file']}", float(ds.get("timestep")),
                      float(want["time"]))
            check_frame(chk, directory, ds.get("file"))
    except (OSError, ValueError, KeyError, ET.ParseError, meshio.ReadError) as exc:
        print(f"check_vtu: {directory}: {exc}", file=sys.stderr)
        return 2
    if chk.failures:
        print(f"check_vtu: {chk.failures} mismatch(es) in {directory}")
        return 1
    print(f"check_vtu: {len(datasets)} frames in {directory} match")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
