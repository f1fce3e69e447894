#!/bin/sh
# The haptic loop's benchmark (docs/haptics.md): 15x15x16 (lattice15x15x16.toml,
# h = 0.1 ms: 10 steps per 1 kHz tick), fast engine, 1 kHz, a 10 s press by
# the emulator on the top centre, over loopback; normal scheduling, then
# --fifo (both processes). Also `rheo live` at 1 kHz side by side, to show the
# adaptive pacer against the old fixed 30 us spin.
#   bench/results/haptic_bench.sh build/release
# Writes bench/results/haptic-<host>/{server,sim}-{normal,fifo}.txt and live-*.txt.
set -eu
build=${1:-build/release}
rheo=$build/apps/rheo/rheo
here=$(dirname "$0")
out=$here/haptic-$(hostname -s)
mkdir -p "$out"
for mode in normal fifo; do
  flag=""; [ $mode = fifo ] && flag=--fifo
  echo "load before: $(cat /proc/loadavg)" > "$out/server-$mode.txt"
  $rheo haptic "$here/lattice15x15x16.toml" --engine fast --contact sphere:1.0 --fmax 100 \
    --listen udp://127.0.0.1:0 --duration 12 --json $flag >> "$out/server-$mode.txt" 2>&1 &
  server=$!
  sleep 0.5
  port=$(sed -n 's/.*udp port \([0-9]*\).*/\1/p' "$out/server-$mode.txt")
  $rheo haptic-sim --connect udp://127.0.0.1:$port --press --from 7,7,16.3 --to 7,7,15.5 --hold 8.5 \
    --json $flag > "$out/sim-$mode.txt" 2>&1 || true
  wait $server || true
  echo "load after: $(cat /proc/loadavg)" >> "$out/server-$mode.txt"
  cat "$out/sim-$mode.txt" "$out/server-$mode.txt"
done
for spin in "" "--spin-us 30"; do
  for fifo in "" "--fifo"; do
    name=live-1khz$(echo "$spin$fifo" | tr -d ' -' | sed 's/^./-&/').txt
    $rheo live "$here/lattice15x15x16.toml" --engine fast --rate 1000 --duration 10 --no-output $spin $fifo \
      > "$out/$name" 2>&1 || true
    echo "== $name"; cat "$out/$name"
  done
done
