#!/usr/bin/env bash
# Cost of a run's output: `rheo run` of an NXxNYxNZ lattice (default 60x60x52:
# 187,200 masses, 1,093,852 edges; base fixed, two forces on top corners as
# in Fig. 9) with the fast engine, at the scenario's default frame interval
# (no [output] every/interval: about 100 frames), without output and with
# each frame encoding, in alternating rounds (one run of each mode per round,
# so every ratio compares runs made side by side).
#   none      --no-output
#   default   no compress/precision keys: topology zlib once, Float32 stored
#   raw       compress = false (raw appended Float32)
#   zlib      compress = true (every array zlib, fastest level, Float32)
#   f64       precision = "float64" (default compressor)
# Prints wall seconds per run, the bytes per frame, each run's ratio to the
# `none` run of its round and the medians of those ratios, and checks that meshio reads the last frame of each mode.
# Usage: bench/output_bench.sh RHEO [STEPS=1000] [ROUNDS=3] [THREADS=1] [LATTICE=60x60x52] [MODES="none default raw zlib f64"]
set -eu
rheo=$1
steps=${2:-1000}
rounds=${3:-3}
threads=${4:-1}
lattice=${5:-60x60x52}
modes=${6:-none default raw zlib f64}
IFS=x read -r nx ny nz <<< "$lattice"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
write_scenario() {  # write_scenario FILE [OUTPUT KEYS...]
  local file=$1
  shift
  cat > "$file" <<TOML
[scenario]
name = "big"
[object]
lattice = [$nx, $ny, $nz]
spacing = 1.0
[material]
k1 = 250.0
c1 = 20.0
c2 = 100.0
mass = 1.0
[time]
step = 0.001
steps = $steps
[[load]]
box = [[$((nx - 2)).9, $((ny - 2)).9, $((nz - 2)).9], [$((nx - 1)).1, $((ny - 1)).1, $((nz - 1)).1]]
force = [6.0, 30.0, 6.0]
start = 0.0
end = 1000.0
[[load]]
box = [[-0.1, -0.1, $((nz - 2)).9], [0.1, 0.1, $((nz - 1)).1]]
force = [-30.0, -15.0, -30.0]
start = 0.0
end = 1000.0
[[fix]]
box = [[-0.1, -0.1, -0.1], [$((nx - 1)).1, $((ny - 1)).1, 0.1]]
[output]
TOML
  printf '%s\n' "$@" >> "$file"
}
write_scenario "$work/default.toml"
write_scenario "$work/raw.toml" "compress = false"
write_scenario "$work/zlib.toml" "compress = true"
write_scenario "$work/f64.toml" 'precision = "float64"'
now() { date +%s.%N; }
# Page cache warm-up: on this VM the guest's first touch of memory runs at about 0.55 GB/s
# (host faults), later writes of freed pages at 5.6-6.7 GB/s (`dd if=/dev/zero bs=16M
# count=120`, three times); without it the first rounds measure the host, not the writer.
# One run's worth of frames (about 2 GB on 60x60x52) is written and removed first.
warm_mb=$(( nx * ny * nz * 105 * 101 / 1000000 + 16 ))
dd if=/dev/zero of="$work/warm" bs=1M count="$warm_mb" status=none
rm -f "$work/warm"
declare -A times ratios
echo "lattice $lattice, $steps steps, $rounds rounds, --threads $threads, $(nproc) CPUs"
for r in $(seq "$rounds"); do
  for mode in $modes; do
    rm -rf "$work/out"
    case $mode in
      none) args=("$work/default.toml" --no-output) ;;
      *) args=("$work/$mode.toml" --out "$work/out") ;;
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
      extra=" frames $frames bytes/frame $(echo "$bytes / $frames" | bc)"
      if [ "$r" = 1 ]; then  # the frames stay readable: meshio reads the last one
        last=$(ls "$work/out"/frame_*.vtu | tail -n 1)
        /usr/bin/python3 -c 'import sys, meshio; m = meshio.read(sys.argv[1]); print(len(m.points), len(m.cells[0].data))' \
          "$last" > "$work/read" || { echo "meshio cannot read $last"; exit 1; }
        extra="$extra (meshio read $(cat "$work/read"))"
      fi
    fi
    if [ "$mode" = none ]; then
      base=$wall
    elif [ -n "${base:-}" ]; then
      ratio=$(echo "scale=3; $wall / $base" | bc)
      extra="$extra ratio $ratio"
      ratios[$mode]="${ratios[$mode]:-} $ratio"
    fi
    echo "round $r $mode: wall ${wall} s, step loop ${loop} s$extra"
    times[$mode]="${times[$mode]:-} $wall"
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
line="median wall:"
for mode in $modes; do line="$line $mode $(echo "${times[$mode]}" | median) s"; done
echo "$line"
line="median of the per-round ratios to none:"
for mode in $modes; do
  [ -n "${ratios[$mode]:-}" ] && line="$line $mode $(echo "${ratios[$mode]}" | median)"
done
echo "$line"
