#!/bin/sh
# Re-makes the committed results of this machine (see README.md):
#   bench/results/measure.sh build/fast
# Writes bench/results/bench-<host>.json and live-<host>-*.txt.
set -eu
build=${1:-build/release}
rheo=$build/apps/rheo/rheo
out=$(dirname "$0")
host=$(hostname -s)
uptime
$rheo bench --seconds 1 --rounds 11 --json-file "$out/bench-$host.json"
for threads in 1 2; do
  $rheo live "$out/lattice15x15x16.toml" --engine fast --threads $threads --rate 10000 --duration 10 --no-output \
    | tee "$out/live-$host-10khz-x$threads.txt" || true
done
$rheo live "$out/lattice15x15x16.toml" --engine fast --rate 10000 --duration 10 --no-output --fifo \
  | tee "$out/live-$host-10khz-x1-fifo.txt" || true
$rheo live "$out/lattice15x15x16.toml" --engine fast --rate 1000 --duration 10 --no-output \
  | tee "$out/live-$host-1khz-x1.txt" || true
uptime
