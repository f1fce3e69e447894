#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang-14 with -fsanitize=fuzzer,
# address,undefined) in build/fuzz and runs each for SECONDS (default 60) on
# its corpus, seeded from scenarios/, tests/data and a few hand-made inputs.
# Prints each target's executions, coverage and crashes; exit 1 on a crash.
# Usage: scripts/fuzz.sh [SECONDS]   (CI runs it for a few seconds each; RHEO_JOBS=N builds with N jobs)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build/fuzz
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DRHEO_FUZZ=ON -DRHEO_RTL=OFF -DRHEO_BUILD_TESTS=OFF -DRHEO_BUILD_BENCH=OFF \
  -DRHEO_BUILD_APPS=OFF "${launcher[@]}" > /dev/null
targets=(fuzz_scenario fuzz_set fuzz_gmsh fuzz_haptic_packet fuzz_serve_message fuzz_checkpoint)
cmake --build "$build" -j "${RHEO_JOBS:-$(nproc)}" --target "${targets[@]}"

# Seeds (the corpora grow in build/fuzz/corpus/TARGET between runs).
seeds=$build/seeds
rm -rf "$seeds" && mkdir -p "$seeds"/{fuzz_scenario,fuzz_set,fuzz_gmsh,fuzz_haptic_packet,fuzz_serve_message,fuzz_checkpoint}
for f in scenarios/*.toml; do grep -q mesh "$f" || cp "$f" "$seeds/fuzz_scenario/"; done
cp tests/data/meshes/*.msh "$seeds/fuzz_gmsh/"
i=0
for s in 'fixed.rounding="half-even"' 'fixed.formats.x=[16, 8]' 'fast.sqrt="approx"' 'hw.rate=1e4' \
         'rtl.modules=4' 'fixed.fatal_overflow=true' 'hw.chips=["xc7a35t"]'; do
  printf '%s' "$s" > "$seeds/fuzz_set/$((i++))"
done
for m in '{"type":"grab","vertex":3,"target":[0,0,1]}' '{"type":"move","target":[0.1,0.2,0.3]}' \
         '{"type":"release"}' '{"type":"param","name":"k1","value":200}' '{"type":"pause"}' \
         '{"type":"step","steps":10}' '{"type":"reset"}' '{"type":"press","centre":[0,0,1],"radius":0.5}'; do
  printf '%s' "$m" > "$seeds/fuzz_serve_message/$((i++))"
done
/usr/bin/python3 - "$seeds/fuzz_haptic_packet" <<'PY'
import struct, sys
d = sys.argv[1]
dev = struct.pack("<IHHQQ6d", 0x56444852, 1, 0, 7, 123456, 0.01, 0.02, 0.03, -0.1, 0.0, 0.2)
force = struct.pack("<IHHQQQ15ddII", 0x46444852, 1, 0, 8, 7, 99, *([0.5] * 15), 4.0, 2, 0)
open(f"{d}/device", "wb").write(dev)
open(f"{d}/force", "wb").write(force)
PY
printf 'RHEOCKPT\1\0\0\0' > "$seeds/fuzz_checkpoint/header"

export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
status=0
summary=$build/fuzz-summary.txt
: > "$summary"
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t
  mkdir -p "$corpus" "$build/crashes/$t"
  log=$build/$t.log
  if ! "$build/tests/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build/crashes/$t/" "$corpus" "$seeds/$t" > "$log" 2>&1; then
    status=1
    echo "$t: CRASH (see $log, inputs in $build/crashes/$t)" | tee -a "$summary"
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1)
  units=$(find "$corpus" -type f | wc -l)
  echo "$t: ${runs:-?} executions in ${seconds} s, ${cov:-cov: ?}, ${ft:-ft: ?}, corpus $units inputs" | tee -a "$summary"
done
exit "$status"
