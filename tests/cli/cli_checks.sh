#!/usr/bin/env bash
# End-to-end checks of the rheo program: exit codes, one-line errors, outputs.
#   cli_checks.sh RHEO_BINARY SCENARIO_DIR WORKDIR
set -uo pipefail
rheo=$1 scenarios=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
. "$here/check_lib.sh"
cat > bad_key.toml <<'T'
[object]
lattice = [3, 3, 3]
[material]
k1 = 250.0
c1 = 20.0
c2 = 100.0
mass = 1.0
[time]
step = 0.001
steps = 10
stepz = 3
T
sed 's/step = 0.001/step = 0.5/' bad_key.toml | grep -v stepz > unstable.toml
printf '[[load]]\nnodes = [26]\nforce = [10.0, 0, 0]\n' >> unstable.toml
sed -i 's/steps = 10/steps = 100000/' unstable.toml

check default-run 0 "" -- "$rheo" run --steps 200 --out default_out
[ -s default_out/cube9.pvd ] && [ -s default_out/frame_000001.vtu ] && [ -s default_out/metrics.csv ] || { echo "FAIL default outputs missing"; failures=$((failures + 1)); }
[ "$(grep -c '<DataSet' default_out/cube9.pvd)" = "$(($(wc -l < default_out/metrics.csv) - 1))" ] || { echo "FAIL frames and metrics rows differ"; failures=$((failures + 1)); }
ls default_out | grep -q tmp && { echo "FAIL temporary file left"; failures=$((failures + 1)); }
check dump-final 0 "" -- "$rheo" run "$scenarios/fig8_single.toml" --no-output --dump-final final.csv

# A scripted [[tool]] press on the reference engine: the contact force rises,
# relaxes while held, and a dent remains after withdrawal (docs/tools.md).
check tool-press 0 "" -- "$rheo" run "$scenarios/press_tool.toml" --engine reference --out press_out
awk -F, 'NR > 1 { f = -$9; if (f > peak) peak = f; if ($1 + 0 == 1.3) hold = f }
         END { ok = peak > 10 && hold > 0 && hold < 0.9 * peak; print (ok ? "ok  " : "FAIL"), "tool-press relaxes: peak", peak, "N, at hold end", hold, "N"; exit !ok }' \
  press_out/tools.csv || failures=$((failures + 1))
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "max_displacement") c = i }
         NR > 1 && $1 + 0 == 1.3 { rel = $c } NR > 1 { last = $c }
         END { ok = last > 0.05 && last < rel; print (ok ? "ok  " : "FAIL"), "tool-press dent:", last, "m after", rel, "m at release"; exit !ok }' \
  press_out/metrics.csv || failures=$((failures + 1))
check tool-refused 2 "[[tool]]: engine 'fixed' does not take tools" -- "$rheo" run "$scenarios/press_tool.toml" --engine fixed --no-output
[ "$(head -1 final.csv)" = "id,x,y,z,vx,vy,vz" ] && [ "$(wc -l < final.csv)" = 3 ] || { echo "FAIL final.csv shape"; failures=$((failures + 1)); }
check no-output-writes-nothing 0 "" -- "$rheo" run "$scenarios/poke.toml" --steps 50 --no-output --out should_not_exist
[ -e should_not_exist ] && { echo "FAIL --no-output wrote files"; failures=$((failures + 1)); }
check unknown-key 2 "bad_key.toml:11: unknown key 'time.stepz'" -- "$rheo" run bad_key.toml
check missing-file 2 "nope.toml: cannot open scenario file" -- "$rheo" run nope.toml
check unknown-engine 2 "unknown engine 'warp'" -- "$rheo" run "$scenarios/poke.toml" --engine warp --steps 1 --no-output
check bad-set 2 "--set fixed: expected section.key=value" -- "$rheo" run --set fixed --steps 1 --no-output
check bad-threads 2 "--threads must be >= 1" -- "$rheo" run --threads 0 --steps 1 --no-output
check unstable-refused 2 "exceeds the explicit-Euler stability estimate" -- "$rheo" run unstable.toml --no-output
check blow-up 3 "run blew up at step" -- "$rheo" run unstable.toml --no-output --force
check blow-up-warns 3 "warning: unstable.toml: time step 0.5 s exceeds" -- "$rheo" run unstable.toml --no-output --force
check bad-option 2 "" -- "$rheo" run --frobnicate
check mesh-info 0 "" -- "$rheo" mesh info --lattice 9x9x9 --json
grep -q '"edges": 3672' out.txt && grep -q '"masses": 729' out.txt && grep -q '"tetrahedra": 2560' out.txt || { echo "FAIL mesh info counts"; cat out.txt; failures=$((failures + 1)); }
check mesh-info-bad 2 "--lattice 9y9: expected counts like 9x9x9" -- "$rheo" mesh info --lattice 9y9
check mesh-info-2d 0 "" -- "$rheo" mesh info "$scenarios/sheet2d.toml"
grep -q "triangles:    400" out.txt || { echo "FAIL 2D mesh info"; cat out.txt; failures=$((failures + 1)); }
# Ctrl-C: the run stops after the current frame and the series stays valid.
"$rheo" run "$scenarios/cube9.toml" --out interrupted >/dev/null 2>&1 &
pid=$!; sleep 0.6; kill -INT $pid; wait $pid; code=$?
frames=$(grep -c '<DataSet' interrupted/cube9.pvd)
if [ "$code" = 130 ] && [ "$frames" -ge 1 ] && [ "$frames" -lt 61 ] && ! ls interrupted | grep -q tmp && tail -1 interrupted/cube9.pvd | grep -q '</VTKFile>'; then
  echo "ok   interrupt ($frames frames, closed index)"
else
  echo "FAIL interrupt: exit $code, $frames frames"; failures=$((failures + 1))
fi
exit $((failures > 0))
