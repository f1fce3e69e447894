#!/usr/bin/env bash
# Writes synthetic_press_reaction.csv: a MADE-UP curve, NOT a measurement. It
# is the reaction force (z, N) at the fixed base of scenarios/fit_press.toml
# (a 4x4x4 block compressed by a scripted sphere), run on the fast engine with
# the three-element k1 = 250 N/m, c1 = 40 N s/m, c2 = 300 N s/m (the scenario
# file itself holds other values: the fit's start), 126 rows over 2.5 s, with
# Gaussian noise of 0.5% of the peak force, seed 1.
# Usage: scenarios/data/make_synthetic_press.sh [path/to/rheo]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rheo="${1:-$here/../../build/release/apps/rheo/rheo}"
"$rheo" synth-test "$here/synthetic_press_reaction.csv" --scenario "$here/../fit_press.toml" --observe reaction:z \
  --params k1=250,c1=40,c2=300 --samples 126 --noise 0.005 --seed 1
