#!/usr/bin/env bash
# Synthesis report of the RTL with Yosys for the paper's Virtex-II family
# (docs/rtl.md "Synthesis"). Usage: scripts/synth.sh [module ...]
# (default: rheo_tem rheo_mpm rheo_top). Writes build/synth/<module>.log and
# prints, per module: flip-flops, LUTs, MULT18X18, RAMB16, estimated slices
# (max(FF, LUT) / 2: a Virtex-II slice holds two 4-input LUTs and two
# flip-flops; a lower bound, packing is not modelled) and the longest
# register-to-register path in cells (ltp over the design without flip-flops).
set -eu
cd "$(dirname "$0")/.."
out=build/synth
mkdir -p "$out"
modules=("$@")
[ ${#modules[@]} -eq 0 ] && modules=(rheo_tem rheo_mpm rheo_top)
printf '%-10s %8s %8s %6s %6s %8s %6s\n' module FF LUT MULT RAMB16 slices depth
for m in "${modules[@]}"; do
  yosys -q -l "$out/$m.log" -p "read_verilog rtl/*.v; synth_xilinx -family xc2v -flatten -top $m; stat; select -set ff t:FD*; select -del @ff; ltp -noff" >/dev/null 2>&1 || {
    yosys -q -l "$out/$m.log" -p "read_verilog rtl/*.v; synth_xilinx -family xc2v -flatten -top $m; stat; delete t:FD*; ltp -noff" >/dev/null
  }
  log="$out/$m.log"
  count() { grep -E "^ +$1 +[0-9]+" "$log" | awk '{s+=$2} END {print s+0}'; }
  ff=$(grep -E '^ +FD[A-Z]* +[0-9]+' "$log" | awk '{s+=$2} END {print s+0}')
  lut=$(grep -E '^ +LUT[1-4] +[0-9]+' "$log" | awk '{s+=$2} END {print s+0}')
  mult=$(count MULT18X18)
  ram=$(grep -E '^ +RAMB16[A-Z0-9_]* +[0-9]+' "$log" | awk '{s+=$2} END {print s+0}')
  slices=$(( (ff > lut ? ff : lut + 1) / 2 ))
  depth=$(grep -oE 'Longest topological path in [^ ]+ \(length=[0-9]+\)' "$log" | tail -1 | grep -oE '[0-9]+\)$' | tr -d ')')
  printf '%-10s %8s %8s %6s %6s %8s %6s\n' "$m" "$ff" "$lut" "$mult" "$ram" "$slices" "${depth:-?}"
done
