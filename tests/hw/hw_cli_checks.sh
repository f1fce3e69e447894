#!/usr/bin/env bash
# End-to-end checks of `rheo hw ...` and `rheo paper timing`: the paper's
# figures, JSON keys, and bad input (one-line error, exit 2).
# Usage: hw_cli_checks.sh RHEO_BINARY TEST_DATA_DIR WORK_DIR
set -u
rheo=$1 data=$2 work=$3
mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# json FILE EXPR: evaluates a Python expression on the parsed JSON as `j`.
json() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"; }

expect_bad_input() {  # expect_bad_input NEEDLE ARGS...: exit 2 and one stderr line naming NEEDLE
  local needle=$1; shift
  "$rheo" "$@" >"$work/out.txt" 2>"$work/err.txt"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "rheo $*: exit $rc, expected 2"
  [ "$(wc -l <"$work/err.txt")" -eq 1 ] || fail "rheo $*: stderr is not one line: $(cat "$work/err.txt")"
  grep -q -- "$needle" "$work/err.txt" || fail "rheo $*: stderr lacks '$needle': $(cat "$work/err.txt")"
}

"$rheo" hw plan --lattice 9x9x9 --modules 1 --clock 33e6 --json >"$work/p9.json" || fail "plan 9x9x9"
[ "$(json "$work/p9.json" "j['cycles_total']")" = 4499 ] || fail "9x9x9 cycles_total != 4499"
for key in masses edges edges_internal edges_crossing cycles_tem cycles_mpm cycles_total step_time_s max_rate_hz \
           bram_per_module bram_total fits; do
  [ "$(json "$work/p9.json" "'$key' in j")" = True ] || fail "plan JSON lacks $key"
done

"$rheo" hw plan --lattice 15x15x16 --modules 1 --clock 33e6 --json >"$work/p16.json" || fail "plan 15x15x16"
[ "$(json "$work/p16.json" "j['cycles_total']")" = 23229 ] || fail "15x15x16 cycles_total != 23229"
[ "$(json "$work/p16.json" "round(j['step_time_s'] * 1e3, 3)")" = 0.704 ] || fail "15x15x16 step time != 0.704 ms"

"$rheo" hw plan --lattice 15x15x16 --modules 4 --clock 66e6 --partition slab --json >"$work/p4.json" || fail "plan x4"
[ "$(json "$work/p4.json" "j['edges_crossing']")" = 1935 ] || fail "z slabs cross != 1935"
[ "$(json "$work/p4.json" "round(j['step_time_s'] * 1e3, 4)")" = 0.0964 ] || fail "z slabs != 0.0964 ms"

# An imported mesh: METIS crosses fewer edges than slabs at the same balance.
mesh="$data/meshes/ellipsoid_fine.msh"
"$rheo" hw plan --mesh "$mesh" --modules 8 --partition slab --json >"$work/es.json" || fail "slab plan of a mesh"
"$rheo" hw plan --mesh "$mesh" --modules 8 --partition metis --json >"$work/em.json" || fail "metis plan of a mesh"
s=$(json "$work/es.json" "j['edges_crossing']"); m=$(json "$work/em.json" "j['edges_crossing']")
[ "$m" -lt "$s" ] || fail "metis $m crossing edges, slabs $s"
[ "$(json "$work/em.json" "j['partition']['imbalance'] <= $(json "$work/es.json" "j['partition']['imbalance']")")" = True ] ||
  fail "metis less balanced than slabs"

"$rheo" paper timing --json >"$work/paper.json" || fail "paper timing"
[ "$(json "$work/paper.json" "len(j['findings']) >= 7")" = True ] || fail "paper timing findings"
"$rheo" paper timing --out "$work/paper.md" >/dev/null || fail "paper timing --out"
grep -q "| 15x15x16, 1 module, 33 MHz | clocks per step | single | - | 23229 |" "$work/paper.md" || fail "markdown row"

"$rheo" hw chips --lattice 15x15x16 --rate 10000 --clock 66e6 --json >"$work/chips.json" || fail "hw chips"
[ "$(json "$work/chips.json" "j['chips']")" = 1 ] || fail "15x15x16 at 10 kHz needs 1 chip"
"$rheo" hw max --rate 1000 --json >"$work/max.json" || fail "hw max"
[ "$(json "$work/max.json" "j['cube']['lattice']")" = "[15, 15, 15]" ] || fail "largest cube at 1 kHz"

expect_bad_input "--modules" hw plan --lattice 9x9x9 --modules 0
expect_bad_input "--clock" hw plan --lattice 9x9x9 --clock 0
# A design that does not fit is an answer (fits: false, the shortfall named), exit 0.
"$rheo" hw plan --lattice 16x16x16 --json >"$work/p16x.json" || fail "hw plan of a design that does not fit: exit $?"
[ "$(json "$work/p16x.json" "j['fits']")" = False ] || fail "16x16x16 fits"
"$rheo" hw plan --lattice 16x16x16 | grep -q "6 over" || fail "16x16x16 plan does not name the shortfall"
expect_bad_input "--rate" hw max --rate 0
expect_bad_input "--partition" hw plan --lattice 9x9x9 --partition random
expect_bad_input "--lattice" hw plan --lattice 9xx9
printf '[device]\nbram_cnt = 10\n' >"$work/bad.toml"
expect_bad_input "bad.toml:2" hw plan --lattice 9x9x9 --hw "$work/bad.toml"
expect_bad_input "device.bram_count" hw plan --lattice 9x9x9 --set device.bram_count=0

[ "$failures" -eq 0 ] && echo "hw cli checks passed"
exit $((failures > 0))
