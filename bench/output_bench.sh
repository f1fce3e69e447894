#!/usr/bin/env bash
# Cost of a run's output on a large object: `rheo run` of a 60x60x52 lattice
# (1,093,852 edges; base fixed, the two Fig. 9 corner forces) with the fast
# engine, at the default frame interval (about 100 frames), without output,
# with raw appended frames and with zlib frames, in alternating rounds.
# Prints wall seconds per round, the ratios of the medians and the bytes per
# frame. Usage: bench/output_bench.sh RHEO [STEPS=1000] [ROUNDS=3] [THREADS=1]
set -eu
rheo=$1
steps=${2:-1000}
rounds=${3:-3}
threads=${4:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
write_scenario() {  # write_scenario FILE COMPRESS
  sed -e "s/@NAME@/big/; s/@NX@/60/g; s/@NY@/60/g; s/@NZ@/52/g; s/@CORNER@/187199/g; s/@LENGTH@/steps = $steps/" \
      -e "s/@FORCE@/6.0, 30.0, 6.0/; s/@LOAD_END@/1000.0/g; s/@X_TOP@/59.1/; s/@Y_TOP@/59.1/; s/@OUTPUT@/compress = $2/" \
      "$(dirname "$0")/../tests/data/block.toml.in" > "$1"
  printf '[[load]]\nnodes = [183600]\nforce = [-30.0, -15.0, -30.0]\nstart = 0.0\nend = 1000.0\n' >> "$1"
}
write_scenario "$work/raw.toml" false
write_scenario "$work/zlib.toml" true
now() { date +%s.%N; }
declare -A times
for r in $(seq "$rounds"); do
  for mode in none raw zlib; do
    rm -rf "$work/out"
    case $mode in
      none) args=("$work/raw.toml" --no-output) ;;
      raw) args=("$work/raw.toml" --out "$work/out") ;;
      zlib) args=("$work/zlib.toml" --out "$work/out") ;;
    esac
    t0=$(now)
    "$rheo" run "${args[@]}" --engine fast --threads "$threads" > "$work/log"
    t1=$(now)
    wall=$(echo "$t1 - $t0" | bc)
    loop=$(sed -n 's/.* in \([0-9.]*\) s (.*/\1/p' "$work/log")
    extra=""
    if [ "$mode" != none ]; then
      frames=$(ls "$work/out" | grep -c '^frame_.*\.vtu$')
      bytes=$(stat -c %s "$work/out"/frame_*.vtu | awk '{s += $1} END {printf "%.0f", s}')
      extra=" frames $frames bytes/frame $((bytes / frames))"
    fi
    echo "round $r $mode: wall ${wall} s, step loop ${loop} s$extra"
    times[$mode]="${times[$mode]:-} $wall"
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
none=$(echo "${times[none]}" | median)
raw=$(echo "${times[raw]}" | median)
zlib=$(echo "${times[zlib]}" | median)
echo "median wall: none $none s, raw $raw s, zlib $zlib s"
echo "ratio raw/none $(echo "scale=3; $raw / $none" | bc), zlib/none $(echo "scale=3; $zlib / $none" | bc)"
