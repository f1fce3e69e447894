#!/usr/bin/env bash
# Writes synthetic_food_compression.csv: a MADE-UP compression test of a soft
# food sample, NOT a measurement. It is the load-unload curve of a stated
# five-element model (docs/materials.md) with Gaussian noise:
#   pressed at 1 mm/s to 5 mm, the tool then withdraws at 1 mm/s; 20 s, 400 rows
#   k1 = 800 N/m, c1 = 400 N s/m, c2 = 4000 N s/m, k3 = 300 N/m, c3 = 1500 N s/m,
#   unloading c2u = 1000 N s/m, c3u = 400 N s/m; noise 0.5% of each column's peak, seed 1.
# Usage: scenarios/data/make_synthetic_food_compression.sh [path/to/rheo]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rheo="${1:-$here/../../build/release/apps/rheo/rheo}"
"$rheo" synth-test "$here/synthetic_food_compression.csv" --model five-element --test load-unload \
  --speed 0.001 --displacement 0.005 --duration 20 --samples 400 --noise 0.005 --seed 1 \
  --params k1=800,c1=400,c2=4000,k3=300,c3=1500,c2u=1000,c3u=400
