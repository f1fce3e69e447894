#!/usr/bin/env bash
# Regenerates the Gmsh test meshes in tests/data/meshes from the .geo files
# there, and records Gmsh's own node/element counts in counts.txt (the tests
# assert them). Needs the gmsh program (GPL; only to regenerate data, not to
# build rheo):  apt-get install -y --no-install-recommends gmsh
#
# Each mesh is generated once, as MSH 4.1 ASCII; the other encodings are
# converted from that file by gmsh, so every encoding holds the same doubles
# and the same node and element order.
set -euo pipefail

command -v gmsh >/dev/null || {
  echo "make-test-meshes.sh: gmsh not found (apt-get install -y --no-install-recommends gmsh)" >&2
  exit 1
}
cd "$(dirname "$0")/../tests/data/meshes"

run() { gmsh "$@" -v 2 >/dev/null; }

# counts NAME FILE: one line "NAME nodes tetrahedra triangles" as Gmsh reads FILE.
counts() {
  local script
  script=$(mktemp --suffix=.geo)
  printf 'Merge "%s";\nPrintf("counts %%g %%g %%g", Mesh.NbNodes, Mesh.NbTetrahedra, Mesh.NbTriangles);\n' \
    "$PWD/$2" >"$script"
  gmsh "$script" -parse_and_exit -v 5 2>&1 | sed -n "s/^counts /$1 /p"
  rm -f "$script"
}

# all_encodings NAME: NAME_41.msh -> NAME_41b.msh, NAME_22.msh, NAME_22b.msh.
all_encodings() {
  run "$1_41.msh" -save -format msh41 -bin -o "$1_41b.msh"
  run "$1_41.msh" -save -format msh22 -o "$1_22.msh"
  run "$1_41.msh" -save -format msh22 -bin -o "$1_22b.msh"
}

# Liver-like ellipsoid, h = 15 mm; the 4.1 ASCII original also carries the
# parametric coordinates of its surface nodes (ellipsoid_41p.msh).
run -3 ellipsoid.geo -setnumber h 0.015 -save_parametric -format msh41 -o ellipsoid_41p.msh
run ellipsoid_41p.msh -save -format msh41 -o ellipsoid_41.msh
all_encodings ellipsoid

# Flat disc of triangles, h = 8 mm.
run -2 disc.geo -setnumber h 0.008 -format msh41 -o disc_41.msh
all_encodings disc

# Finer ellipsoid (h = 6 mm, tetrahedra only) for partitioner and engine tests.
run -3 ellipsoid.geo -setnumber h 0.006 -setnumber capsule 0 -format msh41 -bin -o ellipsoid_fine.msh

{
  echo "# name nodes tetrahedra triangles, as gmsh $(gmsh --version 2>&1) reads each file"
  echo "# (Mesh.NbNodes, Mesh.NbTetrahedra, Mesh.NbTriangles); made by scripts/make-test-meshes.sh"
  counts ellipsoid ellipsoid_41.msh
  counts disc disc_41.msh
  counts ellipsoid_fine ellipsoid_fine.msh
} >counts.txt
cat counts.txt
ls -l ./*.msh
