#!/usr/bin/env bash
# The model, engine, I/O, pacer and haptic tests under AddressSanitizer + UBSan
# (asan preset); the haptic ones parse hostile datagrams.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$(nproc)" --target rheo_model_tests rheo_engine_tests rheo_io_tests \
  rheo_realtime_tests rheo_haptic_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
./build/asan/tests/model/rheo_model_tests
./build/asan/tests/engines/rheo_engine_tests
./build/asan/tests/io/rheo_io_tests
./build/asan/tests/realtime/rheo_realtime_tests
./build/asan/tests/haptic/rheo_haptic_tests
