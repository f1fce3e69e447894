#!/usr/bin/env bash
# Synthesis report of the RTL with Yosys for the paper's Virtex-II family
# (docs/rtl.md "Synthesis"). Usage: scripts/synth.sh [module ...]
# (default: rheo_tem rheo_mpm rheo_multi_top), Q7.8 defaults of every module
# (rheo_multi_top: one Main module, the whole circuit).
# Writes build/synth/<module>.log and prints, per module:
#   FF      flip-flops (FD* cells)
#   LUT     4-input LUTs used as logic (LUT1..LUT4)
#   SRL     LUTs used as 16-bit shift registers (SRL16*: delay lines)
#   MULT    MULT18X18 blocks
#   RAMB16  Block RAMs
#   slices  estimate: max(ceil(FF / 2), ceil((LUT + SRL) / 2)); a Virtex-II
#           slice has two LUTs (or SRLs) and two flip-flops. A lower bound:
#           it assumes perfect packing of LUT/FF pairs (no place and route).
#   with delay lines in SRL16 (Yosys 0.23 does not infer SRL16 for xc2v:
#   "Shift register inference not yet supported"): a second run with
#   rheo_delay as a black box gives the flip-flops outside the delay lines;
#   each delay line of WIDTH w and DEPTH d >= 3 then costs w ceil(d / 16)
#   SRL16E LUTs (shorter lines stay w d flip-flops):
#   FF'     flip-flops outside the delay lines + those of lines with d <= 2
#   SRL'    SRL16E for the lines with d >= 3
#   slices' max(ceil(FF' / 2), ceil((LUT + SRL') / 2))
#   depth   longest register-to-register path in cells (ltp -noff on the
#           flattened netlist with flip-flops and Block RAMs removed: LUTs,
#           carry muxes, a MULT18X18 counts as one).
set -eu
cd "$(dirname "$0")/.."
out=build/synth
mkdir -p "$out"
modules=("$@")
[ ${#modules[@]} -eq 0 ] && modules=(rheo_tem rheo_mpm rheo_multi_top)
printf '%-14s %7s %7s %6s %5s %7s %7s %6s %7s %6s %8s\n' module FF LUT SRL MULT RAMB16 slices depth "FF'" "SRL'" "slices'"
for m in "${modules[@]}"; do
  log="$out/$m.log"
  yosys -q -l "$log" -p "read_verilog rtl/*.v; synth_xilinx -family xc2v -flatten -top $m; tee -o $out/$m.stat stat; delete t:FD* t:RAMB16*; ltp -noff" >/dev/null 2>&1
  sum() { grep -E "^ +$1 +[0-9]+" "$out/$m.stat" | awk '{s+=$2} END {print s+0}'; }
  ff=$(sum 'FD[A-Z]*')
  lut=$(sum 'LUT[1-4]')
  srl=$(sum 'SRL[A-Z0-9]*')
  mult=$(sum 'MULT18X18[A-Z]*')
  ram=$(sum 'RAMB16[A-Z0-9_]*')
  a=$(( (ff + 1) / 2 )); b=$(( (lut + srl + 1) / 2 ))
  slices=$(( a > b ? a : b ))
  depth=$(grep -oE 'Longest topological path in [^ ]+ \(length=[0-9]+\)' "$log" | tail -1 | grep -oE '[0-9]+\)$' | tr -d ')')
  yosys -q -l "$out/$m.bb.log" -p "read_verilog rtl/*.v; blackbox rheo_delay; synth_xilinx -family xc2v -flatten -top $m; tee -o $out/$m.bb.stat stat; tee -o $out/$m.delays dump t:rheo_delay" >/dev/null 2>&1
  ffbb=$(grep -E "^ +FD[A-Z]* +[0-9]+" "$out/$m.bb.stat" | awk '{s+=$2} END {print s+0}')
  read -r ffshort srlx < <(awk '/parameter .*DEPTH/ {d=$NF} /parameter .*WIDTH/ {w=$NF; if (d <= 2) f += w*d; else s += w*int((d+15)/16)} END {print f+0, s+0}' "$out/$m.delays")
  ff2=$(( ffbb + ffshort ))
  a=$(( (ff2 + 1) / 2 )); b=$(( (lut + srl + srlx + 1) / 2 ))
  slices2=$(( a > b ? a : b ))
  printf '%-14s %7s %7s %6s %5s %7s %7s %6s %7s %6s %8s\n' "$m" "$ff" "$lut" "$srl" "$mult" "$ram" "$slices" "${depth:-?}" "$ff2" "$srlx" "$slices2"
done
