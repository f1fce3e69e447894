#!/usr/bin/env bash
# Makes a large tetrahedral mesh with the gmsh program, for benchmarking the
# fast engine's general path on an imported object (docs/fast-engine.md):
# the liver-sized ellipsoid of tests/data/meshes/ellipsoid.geo at target edge
# length H (default 1.7 mm: about 170,000 vertices and 1.2 M edges), written as
# MSH 4.1 binary. Not committed (tens of MB); gmsh takes a minute or two.
#   scripts/make-big-mesh.sh OUT.msh [H]
# gmsh is not needed to build or test rheo; install it with
#   RHEO_INSTALL_GMSH=1 scripts/install-deps.sh
set -euo pipefail
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: make-big-mesh.sh OUT.msh [H in m]" >&2
  exit 2
fi
out=$1 h=${2:-0.0017}
case $out in *.msh) ;; *) echo "make-big-mesh.sh: '$out': the output must end in .msh" >&2; exit 2 ;; esac
command -v gmsh >/dev/null || {
  echo "make-big-mesh.sh: gmsh not found (RHEO_INSTALL_GMSH=1 scripts/install-deps.sh)" >&2
  exit 2
}
geo="$(cd "$(dirname "$0")/.." && pwd)/tests/data/meshes/ellipsoid.geo"
# Tetrahedra only (no capsule triangles), 2 meshing threads.
gmsh -3 "$geo" -setnumber h "$h" -setnumber capsule 0 -nt 2 -format msh41 -bin -o "$out" -v 2 >/dev/null
echo "make-big-mesh.sh: wrote $out (h = $h m)"
