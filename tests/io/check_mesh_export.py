#!/usr/bin/env python3
"""Reads a mesh exported by `rheo mesh export` as .msh and as .vtu with meshio
(an independent reader) and checks that both hold the same points (bit for
bit), the same cells and the expected counts.

Usage: check_mesh_export.py FILE.msh FILE.vtu VERTICES CELLS
Exit status: 0 = equal, 1 = a mismatch (printed), 2 = unreadable input.
"""

import sys

import numpy as np

try:
    import meshio
except ImportError as exc:  # the check must not pass without its reader
    print(f"check_mesh_export: cannot import meshio ({exc}); install python3-meshio", file=sys.stderr)
    sys.exit(2)


def cells_of(mesh, path):
    kinds = [c for c in mesh.cells if c.type in ("tetra", "triangle")]
    if len(kinds) != 1:
        print(f"MISMATCH {path}: expected one block of tetra or triangle cells, got {[c.type for c in mesh.cells]}")
        sys.exit(1)
    return kinds[0].type, np.asarray(kinds[0].data)


def main():
    msh_path, vtu_path, vertices, cells = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    try:
        msh, vtu = meshio.read(msh_path), meshio.read(vtu_path)
    except Exception as exc:  # noqa: BLE001 - any reader failure is unreadable input
        print(f"check_mesh_export: {exc}", file=sys.stderr)
        sys.exit(2)
    failures = []
    if msh.points.shape[0] != vertices or vtu.points.shape[0] != vertices:
        failures.append(f"points: msh {msh.points.shape[0]}, vtu {vtu.points.shape[0]}, expected {vertices}")
    elif not np.array_equal(msh.points, vtu.points):
        failures.append("points differ between .msh and .vtu")
    kind_m, data_m = cells_of(msh, msh_path)
    kind_v, data_v = cells_of(vtu, vtu_path)
    if kind_m != kind_v or data_m.shape != data_v.shape or data_m.shape[0] != cells:
        failures.append(f"cells: msh {kind_m} {data_m.shape}, vtu {kind_v} {data_v.shape}, expected {cells}")
    elif not np.array_equal(data_m, data_v):
        failures.append("cell corners differ between .msh and .vtu")
    for f in failures:
        print("MISMATCH " + f)
    if not failures:
        print(f"mesh-export-equal: {vertices} points, {cells} {kind_m} cells")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
